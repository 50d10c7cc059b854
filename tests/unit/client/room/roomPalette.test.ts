import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { ROOM_LEGEND, ROOM_PALETTE } from "../../../../client/src/room/roomPalette.js";

const ROOM_DIR = new URL("../../../../client/src/room/", import.meta.url);
const MESH_FILES = [
  "RobotModel.ts",
  "PathLines.ts",
  "SonarBeams.ts",
  "RoomShell.ts",
  "StaticObstacles.ts",
  "MovingObstacles.ts",
  "LampBulb.ts",
];

describe("the 3D room's legend", () => {
  it("names each thing once, in the colour the palette gives it", () => {
    const palette = new Set<string>(Object.values(ROOM_PALETTE));
    for (const entry of ROOM_LEGEND) expect(palette.has(entry.color), entry.label).toBe(true);
    const labels = ROOM_LEGEND.map((e) => e.label);
    expect(new Set(labels).size).toBe(labels.length);
  });

  it("shows the sonar beams in both states, the paths and the robot", () => {
    const colors = ROOM_LEGEND.map((e) => e.color);
    for (const key of ["beamEmpty", "beamSeeing", "trail", "plan", "robotBody"] as const)
      expect(colors, key).toContain(ROOM_PALETTE[key]);
  });

  it("every palette colour is used by the meshes, which spell no colour of their own for what the legend names", () => {
    const sources = MESH_FILES.map((f) => readFileSync(new URL(f, ROOM_DIR), "utf8")).join("\n");
    for (const key of Object.keys(ROOM_PALETTE)) expect(sources, key).toContain(`ROOM_PALETTE.${key}`);
    for (const { color } of ROOM_LEGEND) expect(sources.toLowerCase(), color).not.toContain(`"${color}"`);
  });
});

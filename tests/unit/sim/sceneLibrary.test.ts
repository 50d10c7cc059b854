import { readdirSync } from "node:fs";
import { fileURLToPath } from "node:url";
import { describe, expect, it } from "vitest";
import type { Scene } from "../../../shared/scene.js";
import { overlaps, type Box } from "../../../sim/Box.js";
import { loadSceneFile } from "../../../sim/sceneLoader.js";

const DIR = fileURLToPath(new URL("../../../sim/scenes/", import.meta.url));
const FILES = readdirSync(DIR).filter((f) => f.endsWith(".json"));

const tileBox = (col: number, row: number): Box => ({ x: col, y: row, w: 1, h: 1 });

/** A tile is blocked when a permanent static box touches it (ARCHITECTURE.md §5). */
function blocked(scene: Scene, col: number, row: number): boolean {
  return scene.staticObstacles.some((o) => !o.activeMs && overlaps(tileBox(col, row), o));
}

/** The box swept by a moving obstacle over its whole path (the hull of its positions). */
function sweep(o: Scene["movingObstacles"][number]): Box {
  const xs = o.path.map((p) => p.x);
  const ys = o.path.map((p) => p.y);
  const x = Math.min(...xs);
  const y = Math.min(...ys);
  return { x, y, w: Math.max(...xs) - x + o.w, h: Math.max(...ys) - y + o.h };
}

function reachable(scene: Scene): Set<string> {
  const { cols, rows } = scene.room;
  const seen = new Set<string>([`${scene.start.col},${scene.start.row}`]);
  const queue = [scene.start];
  for (let cell = queue.shift(); cell; cell = queue.shift()) {
    for (const [dc, dr] of [
      [1, 0],
      [-1, 0],
      [0, 1],
      [0, -1],
    ] as const) {
      const col = cell.col + dc;
      const row = cell.row + dr;
      const key = `${col},${row}`;
      if (col < 0 || row < 0 || col >= cols || row >= rows || seen.has(key) || blocked(scene, col, row))
        continue;
      seen.add(key);
      queue.push({ col, row });
    }
  }
  return seen;
}

describe("the scene library (sim/scenes)", () => {
  it("has the five scenes the product and the tests use", () => {
    expect(FILES.sort()).toEqual([
      "empty-8x8.json",
      "furnished-10x10.json",
      "l-shaped-10x8.json",
      "mobile-8x8.json",
      "unreachable-end-6x6.json",
    ]);
  });

  it.each(FILES)(
    "%s is valid, named after its file, and keeps the start and end tiles clear",
    async (file) => {
      const scene = await loadSceneFile(`${DIR}${file}`);
      expect(`${scene.name}.json`).toBe(file);
      for (const cell of [scene.start, scene.end]) {
        expect(blocked(scene, cell.col, cell.row)).toBe(false);
        for (const o of scene.movingObstacles)
          expect(overlaps(tileBox(cell.col, cell.row), sweep(o))).toBe(false);
      }
      // no obstacle in front of the sonars: the robot's tile under sonar1 and the end tile before sonar2
      expect(scene.start).toEqual({ col: 0, row: 0 });
      expect(scene.end).toEqual({ col: scene.room.cols - 1, row: scene.room.rows - 1 });
    },
  );

  it.each(FILES.filter((f) => f !== "unreachable-end-6x6.json"))(
    "%s: every free tile, the end included, is reachable from the start",
    async (file) => {
      const scene = await loadSceneFile(`${DIR}${file}`);
      const seen = reachable(scene);
      for (let row = 0; row < scene.room.rows; row++) {
        for (let col = 0; col < scene.room.cols; col++) {
          if (!blocked(scene, col, row)) expect(seen.has(`${col},${row}`), `${col},${row}`).toBe(true);
        }
      }
    },
  );

  it("unreachable-end-6x6: the end is enclosed", async () => {
    const scene = await loadSceneFile(`${DIR}unreachable-end-6x6.json`);
    expect(reachable(scene).has(`${scene.end.col},${scene.end.row}`)).toBe(false);
  });

  it("furnished-10x10: a living room with a table, a sofa, a shelf and a plant", async () => {
    const scene = await loadSceneFile(`${DIR}furnished-10x10.json`);
    expect(scene.staticObstacles.map((o) => o.name)).toEqual(
      expect.arrayContaining(["table", "sofa", "shelf", "plant"]),
    );
  });

  it("mobile-8x8: a ball rolls across the room", async () => {
    const scene = await loadSceneFile(`${DIR}mobile-8x8.json`);
    expect(scene.movingObstacles.map((o) => o.name)).toEqual(["ball"]);
    expect(scene.staticObstacles.map((o) => o.name)).toEqual(["table"]);
  });
});

import { describe, expect, it } from "vitest";
import { parseScene } from "../../../shared/scene.js";
import type { SimEvent, WorldCommand } from "../../../sim/simTypes.js";
import { World } from "../../../sim/World.js";

const scene = parseScene({
  name: "busy",
  room: { cols: 8, rows: 8 },
  robot: { col: 0, row: 0, facing: "s" },
  staticObstacles: [
    { name: "table", x: 3, y: 3, w: 2, h: 1 },
    { name: "bag", x: 0, y: 5, w: 1, h: 1, activeMs: [2000, 9000] },
  ],
  movingObstacles: [
    {
      name: "ball",
      w: 0.6,
      h: 0.6,
      speed: 0.7,
      path: [
        { x: 1.2, y: 5.2 },
        { x: 6.2, y: 1.2 },
      ],
    },
  ],
});

const script: Array<[number, WorldCommand]> = [
  [0, { kind: "forward", ms: -1, id: 1 }],
  [4000, { kind: "turnLeft", ms: 300, id: 2 }],
  [4300, { kind: "forward", ms: -1, id: 3 }],
  [6000, { kind: "halt", id: 4 }],
  [6100, { kind: "turnRight", ms: 300, id: 5 }],
  [6200, { kind: "turnRight", ms: 300, id: 6 }],
  [6500, { kind: "backward", ms: 1500, id: 7 }],
  [7000, { kind: "forward", ms: 800, id: 8 }],
];

/** Run the script, advancing in steps of `stride` ms between commands; returns the trace and final snapshot. */
function trace(stride: number): { events: SimEvent[]; end: ReturnType<World["snapshot"]> } {
  const w = new World(scene);
  const events: SimEvent[] = [];
  const advance = (to: number) => {
    for (let t = w.time() + stride; t < to; t += stride) events.push(...w.advanceTo(t));
    events.push(...w.advanceTo(to));
  };
  for (const [t, cmd] of script) {
    advance(t);
    w.command(cmd, t);
  }
  advance(20_000);
  return { events, end: w.snapshot() };
}

describe("World determinism", () => {
  it("gives the identical trace for the same scene and timed commands", () => {
    const a = trace(50);
    const b = trace(50);
    expect(a.events.length).toBeGreaterThan(20);
    expect(b).toEqual(a);
    expect(a.events.map((e) => e.type)).toContain("collision");
  });

  it("does not depend on how often it is advanced, as long as it is on the step grid", () => {
    expect(trace(10)).toEqual(trace(50));
    expect(trace(1000)).toEqual(trace(50));
    expect(trace(20_000)).toEqual(trace(50));
  });
});

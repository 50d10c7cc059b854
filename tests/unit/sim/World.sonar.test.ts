import { describe, expect, it } from "vitest";
import { measure } from "../../../sim/SonarBank.js";
import { only, runScript, worldOf } from "./simTestScenes.js";

describe("World sonars", () => {
  it("sees the robot on its start tile without reporting at t=0 (clients ask on connect)", () => {
    const w = worldOf();
    expect(w.sonarState()).toEqual([
      { name: "sonar1", distance: 0.5, axis: "y" },
      { name: "sonar2", distance: null, axis: "x" },
    ]);
    expect(w.advanceTo(5000)).toEqual([]);
  });

  it("reports entering a beam, then once more when the robot comes to rest in it, before moveDone", () => {
    const w = worldOf({ robot: { col: 2, row: 0, facing: "w" } });
    const events = runScript(w, [[0, { kind: "forward", ms: 1000, id: 1 }]], 3000);
    // the centre x = 2.5 - 0.002 t comes within half a tile of sonar1's beam (x = 0.5) after t = 750
    expect(events).toEqual([
      { type: "sonar", at: 760, name: "sonar1", distance: 0.5, axis: "y" },
      { type: "sonar", at: 1000, name: "sonar1", distance: 0.5, axis: "y" },
      { type: "moveDone", at: 1000, id: 1, kind: "forward", elapsedMs: 1000 },
    ]);
  });

  it("reports leaving a beam with distance null", () => {
    const w = worldOf({ robot: { col: 0, row: 0, facing: "e" } });
    const events = runScript(w, [[0, { kind: "forward", ms: 500 }]], 1000);
    expect(only(events, "sonar")).toEqual([
      { type: "sonar", at: 250, name: "sonar1", distance: null, axis: "y" },
    ]);
    expect(w.sonarState()[0]?.distance).toBeNull();
  });

  it("reports a changing distance at most every 100 ms, and the exact distance at rest", () => {
    const w = worldOf();
    const sonar = only(runScript(w, [[0, { kind: "forward", ms: 2000 }]], 3000), "sonar");
    const atRest = sonar.at(-1);
    expect(atRest).toEqual({ type: "sonar", at: 2000, name: "sonar1", distance: 4.5, axis: "y" });
    const moving = sonar.slice(0, -1);
    // the first change at the first check point, then every 100 ms: 10, 110, …, 1910
    expect(moving.map((e) => e.at)).toEqual(Array.from({ length: 20 }, (_, i) => 10 + 100 * i));
    for (const e of moving) expect(e.distance).toBe(Math.round((0.5 + 0.002 * e.at) * 100) / 100);
  });

  it("reports once at rest after a turn in the beam, though the distance did not change", () => {
    const w = worldOf();
    const events = runScript(w, [[0, { kind: "turnLeft", ms: 300, id: 5 }]], 1000);
    expect(events).toEqual([
      { type: "sonar", at: 300, name: "sonar1", distance: 0.5, axis: "y" },
      { type: "moveDone", at: 300, id: 5, kind: "turnLeft", elapsedMs: 300 },
    ]);
  });

  it("sees the robot at the end-point with sonar2 on axis x", () => {
    const w = worldOf({ robot: { col: 7, row: 5, facing: "s" } });
    const events = only(runScript(w, [[0, { kind: "forward", ms: 1000 }]], 2000), "sonar");
    expect(events[0]).toEqual({ type: "sonar", at: 760, name: "sonar2", distance: 0.5, axis: "x" });
    expect(w.sonarState()[1]).toEqual({ name: "sonar2", distance: 0.5, axis: "x" });
  });

  it.each([
    ["straight ahead", { x: 0.5, y: 0 }, 0.5, 3.5, 3.5],
    ["just inside half a tile", { x: 0.5, y: 0 }, 0.99, 2, 2],
    ["half a tile aside (edge: not seen)", { x: 0.5, y: 0 }, 1, 2, null],
    ["behind the sonar", { x: 0.5, y: 4 }, 0.5, 3.5, null],
    ["rounded to 0.01", { x: 0.5, y: 0 }, 0.5, 1.23456, 1.23],
  ] as const)("measures %s", (_label, at, x, y, expected) => {
    expect(measure({ name: "sonar1", ...at, facing: "s" }, x, y)).toBe(expected);
  });

  it("measures along an east-facing and a north-facing beam", () => {
    expect(measure({ name: "sonar2", x: 0, y: 2.5, facing: "e" }, 4.5, 2.7)).toBe(4.5);
    expect(measure({ name: "sonar2", x: 3.5, y: 8, facing: "n" }, 3.5, 0.5)).toBe(7.5);
  });
});

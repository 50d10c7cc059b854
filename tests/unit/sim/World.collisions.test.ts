import { describe, expect, it } from "vitest";
import { overlaps, robotBox } from "../../../sim/Box.js";
import { MovingObstacleTrack } from "../../../sim/MovingObstacleTrack.js";
import { only, runScript, worldOf } from "./simTestScenes.js";

const table = { name: "table", x: 0, y: 3, w: 2, h: 1 };

describe("World collisions", () => {
  it.each([
    ["n", 0, 0],
    ["w", 0, 0],
    ["e", 7, 3],
    ["s", 2, 7],
  ] as const)("stops at the floor border facing %s without moving (elapsedMs 0)", (facing, col, row) => {
    const w = worldOf({ robot: { col, row, facing } });
    const events = runScript(w, [[0, { kind: "forward", ms: 500, id: 3 }]], 1000);
    expect(only(events, "collision")).toEqual([
      { type: "collision", at: 10, objectName: "floor-border", id: 3, kind: "forward", elapsedMs: 0 },
    ]);
    expect(w.pose()).toMatchObject({ x: col + 0.5, y: row + 0.5 });
  });

  it("stops at the last pose that did not overlap a static box; backing up elapsedMs returns exactly", () => {
    const w = worldOf({ staticObstacles: [table] });
    const events = runScript(w, [[0, { kind: "forward", ms: -1, id: 1 }]], 5000);
    const [hit] = only(events, "collision");
    expect(hit).toEqual({
      type: "collision",
      at: 1010,
      objectName: "table",
      id: 1,
      kind: "forward",
      elapsedMs: 1000,
    });
    expect(w.pose().y).toBe(2.5);
    w.command({ kind: "backward", ms: hit?.elapsedMs ?? NaN }, 5000);
    w.advanceTo(7000);
    expect(w.pose()).toMatchObject({ x: 0.5, y: 0.5 });
  });

  it("returns exactly after a collision against a fractional box, off the step grid", () => {
    const w = worldOf({ staticObstacles: [{ name: "bag", x: 0.2, y: 4.63, w: 0.3, h: 0.2 }] });
    w.command({ kind: "forward", ms: -1 }, 3.3);
    const [hit] = only(w.advanceTo(5000), "collision");
    expect(hit?.objectName).toBe("bag");
    expect(w.pose().y + 0.5).toBeLessThanOrEqual(4.63);
    expect(w.pose().y + 0.5).toBeGreaterThan(4.63 - 0.021);
    w.command({ kind: "backward", ms: hit?.elapsedMs ?? NaN }, 5000);
    w.advanceTo(9000);
    expect(w.pose().y).toBe(0.5);
  });

  it("does not count touching as overlapping: the robot drives along a box's edge", () => {
    const w = worldOf({ staticObstacles: [{ name: "wall", x: 1, y: 0, w: 2, h: 6 }] });
    const events = runScript(w, [[0, { kind: "forward", ms: -1 }]], 5000);
    expect(only(events, "collision").map((e) => e.objectName)).toEqual(["floor-border"]);
  });

  it.each([
    ["before the window (the box appears after the robot passed)", [3000, 4000], "floor-border"],
    ["inside the window", [1000, 2000], "table"],
    ["after the window (the box is gone)", [0, 500], "floor-border"],
  ] as const)("honours activeMs: %s", (_label, activeMs, expected) => {
    const w = worldOf({ staticObstacles: [{ ...table, activeMs: [...activeMs] }] });
    const events = runScript(w, [[0, { kind: "forward", ms: -1 }]], 6000);
    expect(only(events, "collision").map((e) => e.objectName)).toEqual([expected]);
  });

  it("lets the robot leave a box that appeared over it", () => {
    const w = worldOf({ staticObstacles: [{ name: "bag", x: 0, y: 0, w: 1, h: 1, activeMs: [0, 10_000] }] });
    const events = runScript(w, [[0, { kind: "forward", ms: 1000, id: 1 }]], 2000);
    expect(only(events, "collision")).toEqual([]);
    expect(w.pose().y).toBe(2.5);
  });

  it("stops on a moving obstacle it drives into, at a pose that did not overlap it", () => {
    // The ball bounces between y 5 and 6 in column 0 at 0.5 tiles/s; the robot meets it on its way back up.
    const ball = {
      name: "ball",
      w: 1,
      h: 1,
      speed: 0.5,
      path: [
        { x: 0, y: 5 },
        { x: 0, y: 6 },
      ],
    };
    const w = worldOf({ movingObstacles: [ball] });
    const events = runScript(w, [[0, { kind: "forward", ms: -1, id: 4 }]], 6000);
    expect(only(events, "collision")).toEqual([
      { type: "collision", at: 2410, objectName: "ball", id: 4, kind: "forward", elapsedMs: 2400 },
    ]);
    expect(w.pose().y).toBeCloseTo(5.3, 9);
    const ballAtStop = new MovingObstacleTrack(ball).boxAt(2400);
    expect(overlaps(robotBox(w.pose().x, w.pose().y), ballAtStop)).toBe(false);
  });

  it("reports nothing while a moving obstacle passes over the robot at rest, nor when the robot then leaves it", () => {
    // The ball rolls along row 3 and back (7.2 tiles each way, 1 tile/s): over the robot at (3,3) every lap.
    const ball = {
      name: "ball",
      w: 0.8,
      h: 0.8,
      speed: 1,
      path: [
        { x: 0, y: 3.1 },
        { x: 7.2, y: 3.1 },
      ],
    };
    const w = worldOf({ robot: { col: 3, row: 3, facing: "s" }, movingObstacles: [ball] });
    expect(w.advanceTo(60_000)).toEqual([]);
    w.advanceTo(60_600); // 4 laps of 14.4 s, then 3.0 tiles: the ball covers the robot
    const snap = w.snapshot();
    const ballNow = snap.moving[0] ?? { x: -9, y: -9, w: 0, h: 0 };
    expect(overlaps(robotBox(snap.robot.x, snap.robot.y), ballNow)).toBe(true);
    w.command({ kind: "forward", ms: 1000 }, 60_600);
    const events = w.advanceTo(62_000);
    expect(only(events, "collision")).toEqual([]);
    expect(w.pose().y).toBe(5.5);
  });

  it("counts a new overlap while the robot moves, even when the obstacle closes in too", () => {
    // Head-on: the robot drives east along row 4, the box rolls west along it at 1 tile/s.
    const cart = {
      name: "cart",
      w: 1,
      h: 1,
      speed: 1,
      path: [
        { x: 7, y: 4 },
        { x: 3, y: 4 },
      ],
    };
    const w = worldOf({ robot: { col: 0, row: 4, facing: "e" }, movingObstacles: [cart] });
    const events = runScript(w, [[0, { kind: "forward", ms: -1 }]], 5000);
    // they meet when 1 + 2t = 7 - t (t in s): t = 2 s
    expect(only(events, "collision").map((e) => [e.objectName, e.elapsedMs])).toEqual([["cart", 2000]]);
    expect(w.pose().x).toBe(4.5);
  });

  it("checks the floor first, then statics, then moving obstacles", () => {
    const w = worldOf({
      robot: { col: 0, row: 6, facing: "s" },
      staticObstacles: [{ name: "rug", x: 0, y: 7.9, w: 1, h: 0.1 }],
    });
    const events = runScript(w, [[0, { kind: "forward", ms: -1 }]], 2000);
    expect(only(events, "collision").map((e) => e.objectName)).toEqual(["rug"]);
  });
});

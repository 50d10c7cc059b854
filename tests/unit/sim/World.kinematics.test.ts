import { describe, expect, it } from "vitest";
import { TILE_MS } from "../../../shared/robot.js";
import { SimSnapshotSchema } from "../../../shared/state.js";
import { only, runScript, worldOf } from "./simTestScenes.js";

describe("World kinematics", () => {
  it("moves exactly one tile forward in TILE_MS and reports moveDone with the id at the exact end", () => {
    const w = worldOf();
    const events = runScript(w, [[0, { kind: "forward", ms: TILE_MS, id: 7 }]], 2000);
    expect(w.pose()).toMatchObject({ x: 0.5, y: 1.5, facing: "s", col: 0, row: 1 });
    expect(only(events, "moveDone")).toEqual([
      { type: "moveDone", at: TILE_MS, id: 7, kind: "forward", elapsedMs: TILE_MS },
    ]);
    expect(w.isMoving()).toBe(false);
  });

  it("ends on x.5 exactly after many tiles, even when commands start off the step grid", () => {
    const w = worldOf({ robot: { col: 0, row: 0, facing: "e" } });
    let t = 3.7;
    for (let i = 0; i < 7; i++) {
      w.command({ kind: "forward", ms: TILE_MS }, t);
      t += TILE_MS + 0.3;
      w.advanceTo(t);
    }
    expect(w.pose().x).toBe(7.5);
    expect(w.pose().y).toBe(0.5);
  });

  it("moves backward against its facing", () => {
    const w = worldOf({ robot: { col: 3, row: 3, facing: "e" } });
    runScript(w, [[0, { kind: "backward", ms: TILE_MS * 2 }]], 5000);
    expect(w.pose()).toMatchObject({ x: 1.5, y: 3.5, facing: "e" });
  });

  it("turns 90° over ms, interpolating the heading, and ends on an exact heading", () => {
    const w = worldOf();
    w.command({ kind: "turnRight", ms: 300, id: 1 }, 0);
    w.advanceTo(150);
    expect(w.snapshot().robot).toMatchObject({ heading: 225, moving: true });
    expect(w.pose().facing).toBe("s");
    const events = w.advanceTo(400);
    expect(w.pose()).toMatchObject({ facing: "w", heading: 270 });
    expect(only(events, "moveDone")).toEqual([
      { type: "moveDone", at: 300, id: 1, kind: "turnRight", elapsedMs: 300 },
    ]);
    w.command({ kind: "turnLeft", ms: 1000 }, 400);
    w.advanceTo(900);
    expect(w.pose().heading).toBe(225);
    w.advanceTo(1400);
    expect(w.pose()).toMatchObject({ facing: "s", heading: 180 });
  });

  it("wraps the heading through north", () => {
    const w = worldOf({ robot: { col: 3, row: 3, facing: "n" } });
    w.command({ kind: "turnLeft", ms: 200 }, 0);
    w.advanceTo(100);
    expect(w.pose().heading).toBe(315);
    w.advanceTo(200);
    expect(w.pose()).toMatchObject({ facing: "w", heading: 270 });
  });

  it("halts a translation at once, reporting it interrupted, then answers the halt itself", () => {
    const w = worldOf();
    const events = runScript(
      w,
      [
        [0, { kind: "forward", ms: 1000, id: 1 }],
        [250, { kind: "halt", id: 2 }],
      ],
      3000,
    );
    expect(w.pose().y).toBe(1);
    expect(only(events, "moveDone")).toEqual([
      { type: "moveDone", at: 250, id: 1, kind: "forward", elapsedMs: 250, interrupted: "halt" },
      { type: "moveDone", at: 250, id: 2, kind: "halt", elapsedMs: 0 },
    ]);
  });

  it.each([
    [100, "s"], // a third of the way: back to where it started
    [200, "e"], // two thirds: on to the new facing
  ])("stops a turn at once on a halt at %i ms and settles on the nearer right angle (%s)", (at, facing) => {
    const w = worldOf();
    const events = runScript(
      w,
      [
        [0, { kind: "turnLeft", ms: 300, id: 1 }],
        [at, { kind: "halt", id: 2 }],
      ],
      1000,
    );
    expect(w.pose().facing).toBe(facing);
    expect(w.isMoving()).toBe(false);
    expect(only(events, "moveDone")).toEqual([
      { type: "moveDone", at, id: 1, kind: "turnLeft", elapsedMs: at, interrupted: "halt" },
      { type: "moveDone", at, id: 2, kind: "halt", elapsedMs: 0 },
    ]);
  });

  it("with ms < 0 moves until a collision", () => {
    const w = worldOf();
    const events = runScript(w, [[0, { kind: "forward", ms: -1, id: 9 }]], 10_000);
    expect(only(events, "collision")).toEqual([
      { type: "collision", at: 3510, objectName: "floor-border", id: 9, kind: "forward", elapsedMs: 3500 },
    ]);
    expect(w.pose().y).toBe(7.5);
    expect(only(events, "moveDone")).toEqual([]);
  });

  it("replaces a running translation with a new one, reporting the old one as interrupted", () => {
    const w = worldOf();
    const events = runScript(
      w,
      [
        [0, { kind: "forward", ms: 1000, id: 1 }],
        [500, { kind: "backward", ms: 250, id: 2 }],
      ],
      2000,
    );
    expect(only(events, "moveDone")).toEqual([
      { type: "moveDone", at: 500, id: 1, kind: "forward", elapsedMs: 500, interrupted: "replaced" },
      { type: "moveDone", at: 750, id: 2, kind: "backward", elapsedMs: 250 },
    ]);
    expect(w.pose().y).toBe(1);
  });

  it("ignores a turn during a turn, a translation during a turn and a turn during a translation", () => {
    const w = worldOf({ robot: { col: 3, row: 3, facing: "s" } });
    const events = runScript(
      w,
      [
        [0, { kind: "turnLeft", ms: 300, id: 1 }],
        [100, { kind: "turnRight", ms: 300, id: 2 }],
        [150, { kind: "forward", ms: 300, id: 3 }],
        [400, { kind: "forward", ms: 250, id: 4 }],
        [500, { kind: "turnLeft", ms: 300, id: 5 }],
      ],
      2000,
    );
    expect(only(events, "ignored")).toEqual([
      { type: "ignored", at: 100, id: 2, kind: "turnRight", reason: "a turn (turnLeft) is running" },
      { type: "ignored", at: 150, id: 3, kind: "forward", reason: "a turn (turnLeft) is running" },
      {
        type: "ignored",
        at: 500,
        id: 5,
        kind: "turnLeft",
        reason: "the robot is moving (forward); a turn needs it at rest",
      },
    ]);
    expect(only(events, "moveDone").map((e) => e.id)).toEqual([1, 4]);
    expect(w.pose()).toMatchObject({ x: 4, y: 3.5, facing: "e" });
  });

  it("completes zero-length motions at once", () => {
    const w = worldOf();
    w.command({ kind: "forward", ms: 0, id: 1 }, 40);
    w.command({ kind: "turnRight", ms: 0, id: 2 }, 40);
    const events = only(w.advanceTo(40), "moveDone");
    expect(events.map((e) => [e.at, e.id])).toEqual([
      [40, 1],
      [40, 2],
    ]);
    expect(w.pose()).toMatchObject({ x: 0.5, y: 0.5, facing: "w" });
  });

  it("refuses to go back in time", () => {
    const w = worldOf();
    w.advanceTo(100);
    expect(() => w.advanceTo(50)).toThrow(RangeError);
    expect(() => w.command({ kind: "forward", ms: 10 }, 99)).toThrow(RangeError);
  });

  it("records the visited tiles, the start tile included, and a valid snapshot", () => {
    const w = worldOf();
    expect(w.visitedGrid()[0]).toBe("10000000");
    runScript(
      w,
      [
        [0, { kind: "forward", ms: TILE_MS * 2 }],
        [1000, { kind: "turnLeft", ms: 300 }],
        [1300, { kind: "forward", ms: TILE_MS * 3 }],
      ],
      5000,
    );
    expect(w.visitedGrid().slice(0, 3)).toEqual(["10000000", "10000000", "11110000"]);
    const snap = SimSnapshotSchema.parse(w.snapshot());
    expect(snap).toMatchObject({ t: 5000, robot: { x: 3.5, y: 2.5, heading: 90, moving: false } });
  });
});

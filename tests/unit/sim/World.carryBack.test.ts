import { describe, expect, it } from "vitest";
import { ballBetween, only, runScript, testScene, worldOf } from "./simTestScenes.js";

const ball = ballBetween({ x: 3, y: 3 }, { x: 7, y: 3 });
const bag = { name: "bag", x: 5, y: 0, w: 1, h: 1, activeMs: [0, 2000] };

describe("World.carryBack", () => {
  it("puts a moved robot back on the start pose, at sim time 0, with only the start tile visited", () => {
    const world = worldOf();
    runScript(
      world,
      [
        [0, { kind: "forward", ms: 1000 }],
        [1000, { kind: "turnLeft", ms: 300 }],
      ],
      5000,
    );
    expect(world.pose()).toMatchObject({ col: 0, row: 2, facing: "e" });
    world.carryBack();
    expect(world.time()).toBe(0);
    expect(world.pose()).toEqual({ x: 0.5, y: 0.5, heading: 180, facing: "s", col: 0, row: 0 });
    expect(world.isMoving()).toBe(false);
    expect(world.visitedGrid()[0]).toBe("10000000");
    expect(world.visitedGrid().slice(1).join("")).toMatch(/^0+$/);
  });

  it("halts a running motion first: its answer goes out, then the sonars at the start", () => {
    const world = worldOf();
    world.command({ kind: "forward", ms: -1, id: 7 }, 0);
    world.advanceTo(1000);
    world.carryBack();
    const events = world.advanceTo(0);
    expect(only(events, "moveDone")).toMatchObject([
      { id: 7, kind: "forward", interrupted: "halt", at: 1000 },
      { kind: "halt", at: 1000 },
    ]);
    // sonar1 (0.5, 0, facing s) sees the robot at the start again, 0.5 tiles away
    expect(only(events, "sonar").filter((e) => e.at === 0)).toEqual([
      { type: "sonar", at: 0, name: "sonar1", distance: 0.5, axis: "y" },
    ]);
  });

  it("starts the moving and timed obstacles over: the same commands give the same trace again", () => {
    const world = worldOf({ movingObstacles: [ball], staticObstacles: [bag] });
    const script: Parameters<typeof runScript>[1] = [
      [500, { kind: "turnLeft", ms: 300 }],
      [900, { kind: "forward", ms: -1, id: 1 }],
    ];
    const first = runScript(world, script, 8000);
    const snapshotAt0 = () => world.snapshot().moving;
    world.carryBack();
    expect(world.activeStatics()).toEqual(["bag"]);
    expect(snapshotAt0()).toEqual([{ name: "ball", x: 3, y: 3, w: 1, h: 1 }]);
    const second = runScript(world, script, 8000);
    // the trace after a carry-back is the trace of a fresh world, apart from the carry-back's own sonar report
    expect(second.filter((e) => !(e.type === "sonar" && e.at === 0))).toEqual(first);
    expect(only(first, "collision").length).toBeGreaterThan(0);
  });

  it("loads another scene: its room, its start pose, its sonars; a sonar that saw the robot says it no longer does", () => {
    const world = worldOf();
    const other = testScene({
      name: "other",
      room: { cols: 5, rows: 4 },
      robot: { col: 2, row: 3, facing: "n" },
      sonars: [{ name: "sonar2", x: 5, y: 3.5, facing: "w" }],
    });
    world.loadScene(other);
    expect(world.scene.name).toBe("other");
    expect(world.pose()).toMatchObject({ col: 2, row: 3, facing: "n" });
    expect(world.visitedGrid()).toEqual(["00000", "00000", "00000", "00100"]);
    expect(only(world.advanceTo(0), "sonar")).toEqual([
      { type: "sonar", at: 0, name: "sonar2", distance: 2.5, axis: "x" },
      { type: "sonar", at: 0, name: "sonar1", distance: null, axis: "y" },
    ]);
    // the new room's border is where the robot bumps
    const events = runScript(world, [[0, { kind: "forward", ms: -1, id: 1 }]], 10_000);
    expect(only(events, "collision")).toMatchObject([{ objectName: "floor-border" }]);
    expect(world.pose()).toMatchObject({ col: 2, row: 0 });
  });
});

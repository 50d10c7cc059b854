import { fileURLToPath } from "node:url";
import { describe, expect, it } from "vitest";
import { TILE_MS, TURN_MS } from "../../../../shared/robot.js";
import type { SimEvent, WorldCommand } from "../../../../sim/simTypes.js";
import { loadSceneFile } from "../../../../sim/sceneLoader.js";
import { World } from "../../../../sim/World.js";

const BR = fileURLToPath(new URL("../../../../sim/scenes/legacy/br-2018.js", import.meta.url));

/** Give one command at the world's current time and run until it has ended (World is pure: no clock). */
function run(world: World, cmd: WorldCommand): SimEvent[] {
  const t = world.time();
  world.command(cmd, t);
  const events: SimEvent[] = [];
  for (let until = t + 100; world.isMoving() || events.length === 0; until += 100) {
    if (until > t + 60_000) throw new Error("the command never ended");
    events.push(...world.advanceTo(until));
  }
  return events;
}

/** The one event that ended the command: moveDone or collision. */
function outcome(events: SimEvent[]): SimEvent | undefined {
  const ends = events.filter((e) => e.type === "moveDone" || e.type === "collision");
  expect(ends).toHaveLength(1);
  return ends[0];
}

/** One tile forward, as the cleaner steps; after a collision, back up exactly as far as the move went. */
function step(world: World): SimEvent | undefined {
  const end = outcome(run(world, { kind: "forward", ms: TILE_MS }));
  if (end?.type === "collision") run(world, { kind: "backward", ms: end.elapsedMs });
  return end;
}

function sonar1(world: World): number | null | undefined {
  return world.sonarState()[0]?.distance;
}

describe("the converted [BR] scene in the simulator", () => {
  it("drives: sonar1 sees the start, the walls stop the robot by name, sonar2 sees it at the end", async () => {
    const world = new World(await loadSceneFile(BR));
    expect(world.pose()).toMatchObject({ col: 1, row: 2, facing: "n" });
    expect(world.sonarState()[0]).toEqual({ name: "sonar1", distance: 2, axis: "y" });

    // one tile north, still in sonar1's beam and one tile nearer; then wallUp keeps it off the outer row
    expect(step(world)).toMatchObject({ type: "moveDone", kind: "forward", elapsedMs: TILE_MS });
    expect(world.pose()).toMatchObject({ col: 1, row: 1 });
    expect(sonar1(world)).toBe(1);
    expect(step(world)).toMatchObject({ type: "collision", objectName: "wallUp" });
    expect(world.pose()).toMatchObject({ x: 1.5, y: 1.5 });

    // east along row 1, out of sonar1's beam, to column 8; wallRight is next
    expect(outcome(run(world, { kind: "turnRight", ms: TURN_MS }))).toMatchObject({ type: "moveDone" });
    for (let col = 2; col <= 8; col++) expect(step(world)).toMatchObject({ type: "moveDone" });
    expect(sonar1(world)).toBeNull();
    expect(step(world)).toMatchObject({ type: "collision", objectName: "wallRight" });
    expect(world.pose()).toMatchObject({ x: 8.5, y: 1.5 });

    // south down column 8 to the end tile (8,8), where sonar2 sees the robot one tile away; wallDown below
    run(world, { kind: "turnRight", ms: TURN_MS });
    const events = run(world, { kind: "forward", ms: 7 * TILE_MS, id: 6 });
    expect(outcome(events)).toMatchObject({ type: "moveDone", id: 6 });
    expect(world.pose()).toMatchObject({ col: 8, row: 8, facing: "s" });
    expect(events.filter((e) => e.type === "sonar" && e.name === "sonar2").at(-1)).toMatchObject({
      distance: 1,
    });
    expect(world.sonarState()[1]).toEqual({ name: "sonar2", distance: 1, axis: "x" });
    expect(step(world)).toMatchObject({ type: "collision", objectName: "wallDown" });
    expect(world.visitedGrid()[8]).toBe("0000000010");
  });

  it("bumps into the box in the middle", async () => {
    const world = new World(await loadSceneFile(BR));
    run(world, { kind: "turnRight", ms: TURN_MS });
    step(world);
    step(world); // (3,2)
    run(world, { kind: "turnRight", ms: TURN_MS });
    step(world);
    step(world); // (3,4)
    run(world, { kind: "turnLeft", ms: TURN_MS });
    expect(world.pose()).toMatchObject({ col: 3, row: 4, facing: "e" });
    expect(step(world)).toMatchObject({ type: "collision", objectName: "middle" });
    expect(world.pose()).toMatchObject({ x: 3.5, y: 4.5 });
  });
});

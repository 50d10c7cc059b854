import { existsSync } from "node:fs";
import path from "node:path";
import { describe, expect, it } from "vitest";
import { publicScene, reqScene, systemPerTest } from "./support.js";

/**
 * R-End: stop at the end-point, detected by sonar2, when the room is clean. The run is done only with every
 * reachable tile cleaned and the robot on the end tile (sim ground truth) with sonar2 seeing it within
 * START_DISTANCE; passing the end-point earlier ends nothing, and an end-point sonar2 cannot see is no end.
 */
describe("R-End", () => {
  const boot = systemPerTest();

  it("is done on the end tile, seen by sonar2, with the room clean; the lamp off and the robot still", async () => {
    const sys = await boot({ scene: publicScene("empty-8x8") });
    await sys.ready();
    const end = await sys.runToEnd();
    expect(end).toMatchObject({ phase: "done", reason: null, progress: 1, pose: { col: 7, row: 7 } });
    expect(end.conditions.sonar2).not.toBeNull();
    expect(end.conditions.sonar2).toBeLessThanOrEqual(1);
    const truth = sys.truth();
    expect(truth.pose).toMatchObject({ col: 7, row: 7, x: 7.5, y: 7.5 });
    expect(truth.cleaned).toBe(64);
    // no state said done before the last tile was clean
    for (const s of sys.rec.states.filter((x) => x.phase === "done")) expect(s.progress).toBe(1);
    const moves = sys.rec.moves.length;
    await sys.t.runFor(5000);
    expect(sys.rec.moves.length).toBe(moves);
    expect(sys.world().pose()).toEqual(truth.pose);
    expect(sys.now()?.lamp).toBe("off");
    expect(existsSync(path.join(sys.t.mapsDir, "empty-8x8.json"))).toBe(true);
  });

  it("drives through an end-point it meets early, and comes back to it once the room is clean", async () => {
    // the end-point (3,0) is the only way between the two halves of a 7×2 room: the robot must pass it to
    // clean the far half, long before the room is clean; sonar2 looks down column 3 from the top wall
    const sys = await boot({ scene: reqScene("door-end-7x2") });
    await sys.ready();
    const end = await sys.runToEnd();
    expect(end).toMatchObject({ phase: "done", pose: { col: 3, row: 0 } });
    const early = sys.rec.states.filter(
      (s) => s.phase === "cleaning" && s.pose.col === 3 && s.pose.row === 0,
    );
    expect(early.length, "the robot was on the end tile while cleaning").toBeGreaterThan(0);
    expect(early.some((s) => s.conditions.sonar2 === 0.5 && s.progress < 1)).toBe(true);
    expect(sys.truth().cleaned).toBe(13);
    expect(sys.truth().pose).toMatchObject({ col: 3, row: 0, x: 3.5, y: 0.5 });
  });

  it("is not done at an end-point sonar2 does not see: it waits, then stops", async () => {
    // sonar2 looks along row 0, the end-point is (4,4)
    const sys = await boot({ scene: reqScene("blind-end-5x5") });
    await sys.ready();
    const end = await sys.runToEnd();
    expect(end).toMatchObject({
      phase: "stopped",
      reason: "robot-lost",
      message: "sonar2 does not see the robot at the end-point",
      pose: { col: 4, row: 4 },
    });
    expect(sys.rec.logged(/at the end-point, waiting for sonar2/)).toHaveLength(1);
    expect(sys.truth().pose).toMatchObject({ col: 4, row: 4 });
    expect(existsSync(path.join(sys.t.mapsDir, "blind-end-5x5.json"))).toBe(false);
  });
});

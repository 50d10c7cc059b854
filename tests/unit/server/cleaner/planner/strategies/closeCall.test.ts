import { describe, expect, it } from "vitest";
import type { Pose } from "../../../../../../shared/tiles.js";
import { TileMap } from "../../../../../../server/cleaner/planner/TileMap.js";
import {
  closeCall,
  type CloseCallLimits,
} from "../../../../../../server/cleaner/planner/strategies/closeCall.js";
import { defaultStrategy } from "../../../../../../server/cleaner/planner/strategies/default.js";
import { planLanes } from "../../../../../../server/cleaner/planner/strategies/lanePlan.js";
import { Rollout } from "../../../../../../server/cleaner/planner/strategies/rollout.js";
import { inputFor, roomFor, rulesAt } from "./drive.js";

// Generated room 27 (8×7) on its first run: the robot swept row 0 east from (0,0) and met a shelf at (5,0);
// now on (4,1) facing s, it has row 1 on both sides. The rules' goal is (5,1), on east into the shelf's
// shadow, with row 1 west left for a trip back; the runner-up, (3,1) west, scores the same (a tie, which the
// search's order decided) and its rollout saves 11 moves: row 1 west first, then the rows below, the shadow
// on the way
const map = TileMap.fromRows(["11111x00", "00001000", ...Array<string>(5).fill("00000000")]);
const start: Pose = { col: 0, row: 0, facing: "s" };
const pose: Pose = { col: 4, row: 1, facing: "s" };

function setUp() {
  const { own, score, rules } = rulesAt(map, pose, start);
  const call = (limits: CloseCallLimits, rollout = new Rollout()) =>
    closeCall(map, pose, own, score, { ...rules, rollout }, limits);
  return { own, call };
}

const goalOf = (path: { poses: readonly Pose[] }) => {
  const last = path.poses[path.poses.length - 1];
  return last && { col: last.col, row: last.row };
};

describe("a close call of the rules", () => {
  it("takes the runner-up when its rollout saves more than the margin, and keeps driving to it", () => {
    const { own, call: decide } = setUp();
    expect(goalOf(own)).toEqual({ col: 5, row: 1 });
    const call = decide({ budget: 4000, tie: 0.5, margin: 1 });
    expect(goalOf(call.path)).toEqual({ col: 3, row: 1 });
    expect(call.target).toBe(map.index({ col: 3, row: 1 }));
  });

  it("leaves the rules' goal when the runner-up is not within the tie, saves no more than the margin, or the budget runs out", () => {
    const { own, call: decide } = setUp();
    for (const [budget, tie, margin] of [
      [4000, -0.5, 1],
      [4000, 0.5, 11],
      [40, 0.5, 1],
    ] as const) {
      const call = decide({ budget, tie, margin });
      expect(call.path, `budget ${budget}, tie ${tie}, margin ${margin}`).toBe(own);
      expect(call.target).toBeNull();
    }
    // a saving of 11 moves by the rollouts' count: more than 10
    expect(goalOf(decide({ budget: 4000, tie: 0.5, margin: 10 }).path)).toEqual({
      col: 3,
      row: 1,
    });
  });

  it("remembers the rollouts it played to their end: the next call needs only the runner-up's states", () => {
    const { own, call: decide } = setUp();
    // 1,100 states cover the runner-up's search (86) and the rules' rollout (951), not the runner-up's (777)
    const limits = { budget: 1100, tie: 0.5, margin: 1 };
    const rollout = new Rollout();
    expect(decide(limits, rollout).path).toBe(own);
    // the same decision again (the next one starts mostly where this one's goal ends): the rules' rollout
    // is known, costs no states, and the runner-up's rollout fits
    expect(goalOf(decide(limits, rollout).path)).toEqual({ col: 3, row: 1 });
    // what a rollout remembers is its own: a fresh one runs out again
    expect(decide(limits, new Rollout()).path).toBe(own);
  });

  it("is what the default strategy decides there on a first run, and not with closeCalls off", () => {
    const base = inputFor(map, pose);
    const input = {
      ...base,
      room: roomFor(map, start),
      memory: { ...base.memory, lanes: planLanes(roomFor(map, start), start), mapKnown: false },
    };
    const goal = (on: boolean) => {
      const out = defaultStrategy({ closeCalls: on }).next(input);
      return out.decision.kind === "goal" ? out.decision.goal : null;
    };
    expect(goal(true)).toEqual({ col: 3, row: 1 });
    expect(goal(false)).toEqual({ col: 5, row: 1 });
  });
});

import { describe, expect, it } from "vitest";
import {
  goalScore,
  type GoalPenalties,
} from "../../../../../../server/cleaner/planner/strategies/goalScore.js";
import type { LanePlan } from "../../../../../../server/cleaner/planner/strategies/lanePlan.js";
import { TileMap } from "../../../../../../server/cleaner/planner/TileMap.js";

/** Column lanes swept left to right: a tile's rank is its column. */
const columns = (cols: number, rows: number): LanePlan => ({
  axis: "col",
  rank: Int32Array.from({ length: cols * rows }, (_, i) => i % cols),
  cost: 0,
});
const only = (lane: number, laneReach: number, laneCap = Infinity): GoalPenalties => ({
  edge: 0,
  lane,
  laneReach,
  laneCap,
  cross: 0,
  recheck: 0,
  endBonus: 0,
  endTile: 0,
  nearby: 0,
});

describe("goalScore's lane rank", () => {
  // a 20×2 room cleaned but for a piece of lane 0 left behind (0,1) and lanes 12 and 13 at the far side
  const map = TileMap.fromRows(["11111111111100111111", "01111111111100111111"]);
  const known = new Uint8Array(map.size).fill(1);
  const lanes = columns(20, 2);
  const end = { col: 19, row: 1 };
  const robot = { col: 11, row: 0 };
  const lane13 = map.index({ col: 13, row: 0 });

  it("counts lanes from the first lane with a 0 near the robot, not from a piece far away", () => {
    const score = goalScore(map, known, lanes, end, only(1, 10), robot);
    expect(score(map.index({ col: 12, row: 0 }), 3, 1)).toBe(3);
    expect(score(lane13, 3, 1)).toBe(4);
    // the far piece of lane 0 is ranked before them: no penalty, never below its path cost
    expect(score(map.index({ col: 0, row: 1 }), 12, 3)).toBe(12);
  });

  it("counts them from the first lane anywhere when no 0 is that near", () => {
    expect(goalScore(map, known, lanes, end, only(1, 10_000), robot)(lane13, 3, 1)).toBe(16);
    // from (5,0) no 0 lies within 3 tiles: lane 0 is the first lane
    expect(goalScore(map, known, lanes, end, only(1, 3), { col: 5, row: 0 })(lane13, 3, 1)).toBe(16);
  });

  it("counts at most laneCap lanes: a goal far on costs no more than one laneCap lanes on", () => {
    // from lane 0 (no 0 near): lane 12 is 12 lanes on, lane 13 13, both priced as 2 lanes on
    const capped = goalScore(map, known, lanes, end, only(1, 3, 2), { col: 5, row: 0 });
    expect(capped(map.index({ col: 12, row: 0 }), 3, 1)).toBe(5);
    expect(capped(lane13, 3, 1)).toBe(5);
    // within the cap a lane still costs its rank: lane 13 is one lane on from lane 12, the first near the robot
    expect(goalScore(map, known, lanes, end, only(1, 10, 2), robot)(lane13, 3, 1)).toBe(4);
  });
});

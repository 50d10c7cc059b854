import type { RoomInfo } from "../../../../../../shared/scene.js";
import { FACING_DELTA, turnLeft, turnRight, type Cell, type Pose } from "../../../../../../shared/tiles.js";
import { ObstacleLedger } from "../../../../../../server/cleaner/planner/ObstacleLedger.js";
import type {
  GoalStrategy,
  StrategyInput,
} from "../../../../../../server/cleaner/planner/strategies/GoalStrategy.js";
import { nearest } from "../../../../../../server/cleaner/planner/nearest.js";
import { reachable } from "../../../../../../server/cleaner/planner/reachable.js";
import { SearchScratch } from "../../../../../../server/cleaner/planner/SearchScratch.js";
import { TILE_CODE, type TileMap } from "../../../../../../server/cleaner/planner/TileMap.js";
import { goalScore } from "../../../../../../server/cleaner/planner/strategies/goalScore.js";
import { planLanes } from "../../../../../../server/cleaner/planner/strategies/lanePlan.js";
import type { RolloutRules } from "../../../../../../server/cleaner/planner/strategies/rollout.js";
import type { GoalPenalties } from "../../../../../../server/cleaner/planner/strategies/goalScore.js";

/** The default strategy's costs and penalties (DefaultStrategyOptions), for tests that set its parts up. */
export const costs = { forward: 1, turn: 1, suspect: 2, backward: 1, backwardUnknown: 1 };
export const penalties: GoalPenalties = {
  edge: 0.5,
  lane: 1,
  laneReach: 16,
  laneCap: 2,
  cross: 1,
  recheck: 1,
  endBonus: 2,
  endTile: 6,
  nearby: 2,
};

export function roomFor(map: TileMap, robot: Pose): RoomInfo {
  return {
    name: "t",
    cols: map.cols,
    rows: map.rows,
    start: { col: 0, row: 0 },
    end: { col: map.cols - 1, row: map.rows - 1 },
    robot,
  };
}

export function inputFor(map: TileMap, pose: Pose, now = 0): StrategyInput {
  return {
    map,
    pose,
    room: roomFor(map, pose),
    memory: { ledger: ObstacleLedger.empty(map.size, map.cols), gaveUp: false },
    now,
  };
}

/**
 * Follow a strategy on a map with no hidden obstacles: drive each chosen path to its end, cleaning the
 * tiles on the way, and list the goals in the order they were chosen.
 */
export function goalsInOrder(strategy: GoalStrategy, start: StrategyInput, limit = 200): Cell[] {
  let { map, pose } = start;
  let memory = start.memory;
  const goals: Cell[] = [];
  for (let k = 0; k < limit; k++) {
    const out = strategy.next({ ...start, map, pose, memory });
    ({ map, memory } = out);
    if (out.decision.kind !== "goal") return goals;
    goals.push(out.decision.goal);
    for (const m of out.decision.path.moves) {
      if (m === "w" || m === "s") {
        const sign = m === "w" ? 1 : -1;
        const { dc, dr } = FACING_DELTA[pose.facing];
        pose = { ...pose, col: pose.col + sign * dc, row: pose.row + sign * dr };
        map = map.visit(pose);
      } else pose = { ...pose, facing: m === "a" ? turnLeft(pose.facing) : turnRight(pose.facing) };
    }
  }
  throw new Error(`no end after ${limit} goals`);
}

/**
 * The rules' goal score on `map` from `pose`, their goal, and what a rollout needs, as the default strategy
 * sets them up (lanes planned from `start`, the robot's pose at START).
 */
export function rulesAt(map: TileMap, pose: Pose, start: Pose = pose) {
  const scratch = new SearchScratch();
  const known = reachable(map, pose, (c) => c === TILE_CODE.free || c === TILE_CODE.clean, scratch);
  const room = roomFor(map, start);
  const lanes = planLanes(room, start);
  const score = goalScore(map, known, lanes, room.end, penalties, pose);
  const own = nearest(map, pose, score, costs, scratch);
  if (!own) throw new Error("no goal");
  const rules: RolloutRules = { lanes, end: room.end, penalties, costs, scratch };
  return { score, own, rules };
}

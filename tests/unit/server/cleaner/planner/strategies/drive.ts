import type { RoomInfo } from "../../../../../../shared/scene.js";
import { FACING_DELTA, turnLeft, turnRight, type Cell, type Pose } from "../../../../../../shared/tiles.js";
import { ObstacleLedger } from "../../../../../../server/cleaner/planner/ObstacleLedger.js";
import type {
  GoalStrategy,
  StrategyInput,
} from "../../../../../../server/cleaner/planner/strategies/GoalStrategy.js";
import type { TileMap } from "../../../../../../server/cleaner/planner/TileMap.js";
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

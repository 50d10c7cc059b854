import { FACING_DELTA, type Cell, type Pose } from "../../../../shared/tiles.js";
import { plan } from "../astar.js";
import { nearest, type GoalScore } from "../nearest.js";
import type { MoveCosts, Path } from "../Path.js";
import { reachable } from "../reachable.js";
import type { SearchScratch } from "../SearchScratch.js";
import { TILE_CODE, TileMap } from "../TileMap.js";
import { goalScore, type GoalPenalties } from "./goalScore.js";
import type { LanePlan } from "./lanePlan.js";

const { free: ZERO, clean: CLEAN } = TILE_CODE;

/** What a rollout needs besides the map and the pose: the rules' lane plan, penalties and costs. */
export interface RolloutRules {
  readonly lanes: LanePlan;
  readonly end: Cell;
  readonly penalties: GoalPenalties;
  readonly costs: MoveCosts;
  readonly scratch: SearchScratch;
}

/**
 * The moves the goal-by-goal rules would still need on `map` from `pose` if the map were true (every tile
 * not met yet free, every suspect an obstacle): straight on along the lane while the tile ahead is
 * uncleaned, else the goal goalScore ranks first, driven to its end; then the way to the end-point.
 * `limit` caps the moves counted (a rollout longer than the best so far need not finish).
 */
export function rollout(start: TileMap, from: Pose, rules: RolloutRules, limit: number): number {
  const { lanes, end, penalties, costs, scratch } = rules;
  let map = TileMap.of(start.cols, start.rows, start.cells.replace(/[tp]/g, "x"));
  let pose = from;
  let moves = 0;
  const vertical = lanes.axis === "col";
  const passable = (code: number): boolean => code === ZERO || code === CLEAN;
  while (moves < limit) {
    const along = vertical === (pose.facing === "n" || pose.facing === "s");
    const { dc, dr } = FACING_DELTA[pose.facing];
    const ahead = { col: pose.col + dc, row: pose.row + dr };
    if (along && map.contains(ahead) && map.get(ahead) === "0") {
      pose = { ...pose, ...ahead };
      map = map.visit(ahead);
      moves++;
      continue;
    }
    const known = reachable(map, pose, passable, scratch);
    const score: GoalScore = goalScore(map, known, lanes, end, penalties, pose);
    const path = nearest(map, pose, score, costs, scratch);
    if (!path) break;
    for (const p of path.poses) map = map.visit(p);
    moves += path.moves.length;
    pose = path.poses[path.poses.length - 1] ?? pose;
  }
  if (moves >= limit) return limit;
  const home = plan(map, pose, end, costs, scratch);
  return moves + (home ? home.moves.length : 0);
}

/** A goal's path from the rules' search, with the moves a rollout from its end says are left after it. */
export function rolloutCost(
  map: TileMap,
  from: Pose,
  path: Path,
  rules: RolloutRules,
  limit: number,
): number {
  let m = map;
  for (const p of path.poses) m = m.visit(p);
  const last = path.poses[path.poses.length - 1] ?? from;
  return path.moves.length + rollout(m, last, rules, limit - path.moves.length);
}

import type { Cell, Pose } from "../../../../shared/tiles.js";
import type { Path } from "../Path.js";
import type { Route } from "./GoalStrategy.js";

function samePose(a: Pose, b: Pose): boolean {
  return a.col === b.col && a.row === b.row && a.facing === b.facing;
}

/**
 * What is left of `path` (from `from` to `goal`) once its first move is done: the route to remember while
 * the session sends that move. Null when the first move is the last.
 */
export function restAfterFirst(from: Pose, goal: Cell, path: Path): Route | null {
  const next = path.poses[0];
  if (next === undefined || path.moves.length < 2) return null;
  const rest: Path = { moves: path.moves.slice(1), poses: path.poses.slice(1), cost: path.cost - 1 };
  return { from: next, goal, path: rest };
}

/**
 * The remembered route, when the robot stands where it expects to (its last move succeeded; a bump leaves
 * the robot where it was, so the route is dropped and the strategy plans again).
 */
export function routeFrom(route: Route | null | undefined, pose: Pose): Route | null {
  return route && route.path.moves.length > 0 && samePose(route.from, pose) ? route : null;
}

import type { Pose } from "../../../../shared/tiles.js";
import type { GoalScore } from "../nearest.js";
import type { Path } from "../Path.js";
import type { TileMap } from "../TileMap.js";
import { laneCells } from "./laneCells.js";
import type { Rollout, RolloutRules } from "./rollout.js";

/** The goal the endgame drives to, and the tile to keep driving to while it is a 0 (null: the rules' own). */
export interface EndgameChoice {
  readonly path: Path;
  readonly target: number | null;
}

/**
 * The endgame of a first run (few 0s left, little of the room a guess, the way to the end-point weighing
 * most): the rules' goal `found` and the best goals of `k - 1` other boustrophedon cells of the space
 * believed free (laneCells: each next one excludes the cell of the goal before) are each followed by a
 * rollout of the rules over the believed map, and the cheapest total wins if it saves more than `margin`
 * moves over the best before it, the rules' own first (the rollout takes every tile not met yet for free
 * floor: a saving that small is within its guess). The
 * rollouts and the searches for the other cells' goals share `budget` search states; a candidate not found
 * or rolled out within it is not chosen, and when the rules' own rollout runs out, nothing is compared: the
 * rules' goal stands.
 */
export function endgameGoal(
  map: TileMap,
  pose: Pose,
  found: Path,
  score: GoalScore,
  rules: RolloutRules,
  rollout: Rollout,
  k: number,
  budget: number,
  margin: number,
): EndgameChoice {
  if (k < 2) return { path: found, target: null };
  rollout.budget(budget);
  const own = rollout.cost(map, pose, found, rules, Infinity);
  if (own === null) return { path: found, target: null };
  const { cell: cellOf, count } = laneCells(map, rules.lanes.axis);
  let best = found;
  let bestCost = own;
  // per cell + 1 (a p goal's tile is in none, -1): whether its goals are left out
  const excluded = new Uint8Array(count + 1);
  const other: GoalScore = (i, g, f) =>
    excluded[(cellOf[i] as number) + 1] === 1 ? Infinity : score(i, g, f);
  let candidate = found;
  for (let n = 1; n < k; n++) {
    const last = candidate.poses[candidate.poses.length - 1] ?? pose;
    excluded[(cellOf[map.index(last)] as number) + 1] = 1;
    const alt = rollout.nearest(map, pose, other, rules);
    if (!alt) break;
    const cost = rollout.cost(map, pose, alt, rules, bestCost - margin);
    if (cost === null) break;
    if (cost + margin < bestCost) {
      best = alt;
      bestCost = cost;
    }
    candidate = alt;
  }
  const goal = best.poses[best.poses.length - 1];
  return { path: best, target: best !== found && goal ? map.index(goal) : null };
}

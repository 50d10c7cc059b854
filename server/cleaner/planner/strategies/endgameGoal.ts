import type { Pose } from "../../../../shared/tiles.js";
import type { GoalScore } from "../nearest.js";
import type { Path } from "../Path.js";
import type { TileMap } from "../TileMap.js";
import { laneCells } from "./laneCells.js";
import type { LanePlan } from "./lanePlan.js";
import type { Rollout, RolloutRules } from "./rollout.js";

/**
 * Lanes planned anew win on a saving of more than the margin and this many moves more: the rest of the run
 * follows them, a bigger step than one goal (with the margin alone, public fixed-8x8 went 98 → 101 moves
 * and unreachable-end-6x6 46 → 49; docs/performance.md, "First runs: lanes planned anew in the endgame")
 */
const RELANE_EXTRA = 2;

/**
 * The goal the endgame drives to, the tile to keep driving to while it is a 0 (null: the rules' own), and
 * the lanes the rules sweep from now on when the lanes planned anew won (null: the run's own).
 */
export interface EndgameChoice {
  readonly path: Path;
  readonly target: number | null;
  readonly lanes: LanePlan | null;
}

/** How many candidates the endgame compares (`k`), the search states they share, and the saving that wins. */
export interface EndgameLimits {
  readonly k: number;
  readonly budget: number;
  readonly margin: number;
}

/** Lanes planned anew from where the robot stands, and the rules' goal score with them. */
export interface Relane {
  readonly lanes: LanePlan;
  readonly score: GoalScore;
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
 * rules' goal stands. Last, with what is left of the budget, `relane`: the goal the rules would choose with
 * lanes planned anew from the robot's pose (planLanes: the cheapest sweep of the empty room from here to the
 * end-point, either axis), rolled out with those lanes; chosen on a saving of more than `margin` and
 * RELANE_EXTRA, the run sweeps them from then on (the lanes planned at START, for the empty room, may suit
 * the part left badly).
 */
export function endgameGoal(
  map: TileMap,
  pose: Pose,
  found: Path,
  score: GoalScore,
  rules: RolloutRules,
  rollout: Rollout,
  { k, budget, margin }: EndgameLimits,
  relane?: () => Relane,
): EndgameChoice {
  if (k < 2) return { path: found, target: null, lanes: null };
  rollout.budget(budget);
  const own = rollout.cost(map, pose, found, rules, Infinity);
  if (own === null) return { path: found, target: null, lanes: null };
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
  const choice = { path: best, target: best !== found && goal ? map.index(goal) : null, lanes: null };
  if (!relane || rollout.remaining <= 0) return choice;
  // planned only when the budget has states left for it (large rooms seldom do: their goals are far apart)
  const { lanes, score: relaneScore } = relane();
  const alt = rollout.nearest(map, pose, relaneScore, rules);
  if (!alt) return choice;
  const cost = rollout.cost(map, pose, alt, { ...rules, lanes }, bestCost - margin - RELANE_EXTRA);
  // the rules with the new lanes choose their goal again at the next decision: no tile is kept
  return cost !== null && cost + margin + RELANE_EXTRA < bestCost
    ? { path: alt, target: null, lanes }
    : choice;
}

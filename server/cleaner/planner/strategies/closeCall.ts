import { FACINGS, type Pose } from "../../../../shared/tiles.js";
import type { GoalScore } from "../nearest.js";
import type { Path } from "../Path.js";
import type { SearchGrid } from "../StateSearch.js";
import { TILE_CODE, type TileMap } from "../TileMap.js";
import type { Rollout, RolloutRules } from "./rollout.js";

const { free: ZERO } = TILE_CODE;

/** The goal a close call drives to, and the tile to keep driving to while it is a 0 (null: the rules' own). */
export interface CloseCallChoice {
  readonly path: Path;
  readonly target: number | null;
}

/** How close a call is (`tie`), the saving that settles it (`margin`), and the search states it may use. */
export interface CloseCallLimits {
  readonly budget: number;
  readonly tie: number;
  readonly margin: number;
}

/** `path`'s goal as `score` ranks it. */
function scoreOf(map: TileMap, path: Path, score: GoalScore): number {
  const last = path.poses[path.poses.length - 1];
  return last ? score(map.index(last), path.cost, FACINGS.indexOf(last.facing)) : Infinity;
}

/**
 * A close call of the goal-by-goal rules, before the endgame: when the runner-up (the goal `score` ranks
 * first once the rules' goal `found` is left out) scores within `tie` of it, the penalties cannot tell the
 * two apart (they come in halves: a tie, or an uncleaned neighbour more), and which one the search meets
 * first decided. Then both are followed by a rollout of the rules over the believed map (every tile not met
 * yet free: strategies/rollout.ts), and the runner-up is taken when it saves more than `margin` moves. The
 * search for the runner-up and both rollouts share `budget` search states (a count, never a time); when
 * they run out, the rules' goal stands, so in a large room, early on, nothing changes. The rollouts remember
 * the states they pass (Rollout.cost's `remember`): the rules' rollout at the next decision mostly starts
 * where this one's goal ended, and costs no states then (close calls run out half as often). A rollout over a
 * guess misled the rules when it overruled them outright (docs/performance.md, "First runs: where the
 * moves go"); here it only settles what the rules leave open. `rules.grid`: what the rules' own search read
 * (farEnd's crossings), so the runner-up's score is counted as theirs.
 */
export function closeCall(
  map: TileMap,
  pose: Pose,
  found: Path,
  score: GoalScore,
  rules: RolloutRules & { readonly rollout: Rollout; readonly grid?: SearchGrid },
  { budget, tie, margin }: CloseCallLimits,
): CloseCallChoice {
  const { rollout } = rules;
  const own = { path: found, target: null };
  const last = found.poses[found.poses.length - 1];
  if (!last) return own;
  const goal = map.index(last);
  rollout.budget(budget);
  const others: GoalScore = (i, g, f) => (i === goal ? Infinity : score(i, g, f));
  const alt = rollout.nearest(map, pose, others, rules, rules.grid);
  const altLast = alt?.poses[alt.poses.length - 1];
  if (!alt || !altLast || scoreOf(map, alt, score) - scoreOf(map, found, score) > tie) return own;
  const rulesCost = rollout.cost(map, pose, found, rules, Infinity, true);
  if (rulesCost === null) return own;
  const altCost = rollout.cost(map, pose, alt, rules, rulesCost - margin, true);
  if (altCost === null || altCost + margin >= rulesCost) return own;
  const tile = map.index(altLast);
  return { path: alt, target: map.cells.charCodeAt(tile) === ZERO ? tile : null };
}

import type { Cell, Pose } from "../../../shared/tiles.js";
import { assertCosts, DEFAULT_COSTS, type MoveCosts, type Path } from "./Path.js";
import { SearchScratch } from "./SearchScratch.js";
import type { Estimate } from "./StateSearch.js";
import type { TileMap } from "./TileMap.js";

/**
 * The fewest turns needed before a robot facing `f` (0 n, 1 e, 2 s, 3 w) can close the offset (dc, dr):
 * none when already facing the only direction needed, one more for each other direction, two to reverse.
 * It changes by at most one per turn and never grows on a forward move toward the goal, so together with
 * the Manhattan distance it is a consistent (hence admissible) heuristic.
 */
export function minTurns(f: number, dc: number, dr: number): number {
  const needs = (dc !== 0 ? 1 : 0) + (dr !== 0 ? 1 : 0);
  if (needs === 0) return 0;
  const facingNeeded = f === 0 ? dr < 0 : f === 1 ? dc > 0 : f === 2 ? dr > 0 : dc < 0;
  if (facingNeeded) return needs - 1;
  if (needs === 2) return 2;
  const reversed = f === 0 ? dr > 0 : f === 1 ? dc < 0 : f === 2 ? dr < 0 : dc > 0;
  return reversed ? 2 : 1;
}

/**
 * minTurns for a robot that may also drive backward: a heading on the axis of an offset closes it either
 * way, so only a change of axis costs a turn. Consistent for the same reasons.
 */
export function minAxisTurns(f: number, dc: number, dr: number): number {
  const vertical = f === 0 || f === 2;
  if (dc !== 0 && dr !== 0) return 1;
  if (dc !== 0) return vertical ? 1 : 0;
  if (dr !== 0) return vertical ? 0 : 1;
  return 0;
}

/** plan's A* estimate to `goal` on a map `cols` tiles wide: Manhattan steps plus the fewest turns. */
export function towards(cols: number, goal: Cell, costs: MoveCosts): Estimate {
  const step = Math.min(costs.forward, costs.backward ?? Infinity);
  const turnsFor = costs.backward === undefined ? minTurns : minAxisTurns;
  return (cell, f) => {
    const dc = goal.col - (cell % cols);
    const dr = goal.row - ((cell / cols) | 0);
    return (Math.abs(dc) + Math.abs(dr)) * step + turnsFor(f, dc, dr) * costs.turn;
  };
}

/**
 * A* over (tile, facing) with the moves w (one tile forward, only onto a walkable tile of the room),
 * a and d (90° turns in place), and s (one tile backward onto a 0 or 1 tile) when `costs.backward` is set. `goal` is a tile, or any tile a predicate accepts (then it is Dijkstra,
 * nearest by path cost). Never mutates `map`. Returns the cheapest path, or null when there is none.
 * `scratch`: the caller's reusable search memory (a fresh one when not given).
 */
export function plan(
  map: TileMap,
  from: Pose,
  goal: Cell | ((c: Cell) => boolean),
  costs: MoveCosts = DEFAULT_COSTS,
  scratch: SearchScratch = new SearchScratch(),
): Path | null {
  assertCosts(costs);
  let score: (tile: number, g: number) => number;
  let estimate: Estimate = null;
  if (typeof goal === "function") {
    score = (tile, g) => (goal(map.cellAt(tile)) ? g : Infinity);
  } else {
    if (!map.contains(goal)) return null;
    const target = map.index(goal);
    score = (tile, g) => (tile === target ? g : Infinity);
    estimate = towards(map.cols, goal, costs);
  }
  return scratch.withSearch(map.size, (search) => {
    const state = search.run(map, from, score, estimate, costs);
    return state < 0 ? null : search.path(map, from, state);
  });
}

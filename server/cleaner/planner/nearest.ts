import type { Pose } from "../../../shared/tiles.js";
import { assertCosts, DEFAULT_COSTS, type MoveCosts, type Path } from "./Path.js";
import { SearchScratch } from "./SearchScratch.js";
import type { SearchGrid } from "./StateSearch.js";
import type { TileMap } from "./TileMap.js";

/**
 * Ranks a reachable tile as a goal: Infinity when it is none, else its path cost `g` plus any penalty >= 0
 * (a strategy's preference), which may depend on the heading the robot arrives with (`facing`, 0..3 for
 * n e s w). Called with tile indices (`row * cols + col`) in the search's inner loop.
 */
export type GoalScore = (tile: number, g: number, facing: number) => number;

/**
 * The multi-target search the strategies use: Dijkstra from `from` to the goal with the lowest score (by
 * default the nearest by path cost, turns included). Tiles are only reached through walkable ones, so a
 * goal the known map encloses is never returned. Null when no goal can be reached. `scratch`: the caller's
 * reusable search memory (a fresh one when not given). `grid`: what the search reads, the map's own tiles by
 * default (one with extra costs per tile: farEnd's crossings).
 */
export function nearest(
  map: TileMap,
  from: Pose,
  score: GoalScore,
  costs: MoveCosts = DEFAULT_COSTS,
  scratch: SearchScratch = new SearchScratch(),
  grid: SearchGrid = map,
): Path | null {
  assertCosts(costs);
  return scratch.withSearch(map.size, (search) => {
    const state = search.run(grid, from, score, null, costs);
    return state < 0 ? null : search.path(map, from, state);
  });
}

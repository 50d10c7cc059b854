import type { Pose } from "../../../shared/tiles.js";
import { assertCosts, DEFAULT_COSTS, type MoveCosts, type Path } from "./Path.js";
import { StateSearch } from "./StateSearch.js";
import type { TileMap } from "./TileMap.js";

/** Orders two equally cheap arrival poses: negative when `a` is the better target. */
export type PreferPose = (a: Pose, b: Pose) => number;

/**
 * The multi-target search the strategies use: Dijkstra from `from` to the cheapest tile (by path cost,
 * turns included) whose index `isGoal` accepts. Tiles are only reached through walkable ones, so a goal
 * the known map encloses is never returned. When several goals cost the same, `prefer` picks among them
 * (default: the first one found). Null when no goal can be reached.
 */
export function nearest(
  map: TileMap,
  from: Pose,
  isGoal: (index: number) => boolean,
  costs: MoveCosts = DEFAULT_COSTS,
  prefer?: PreferPose,
): Path | null {
  assertCosts(costs);
  return StateSearch.with(map.size, (search) => {
    const found = search.run(map, from, isGoal, null, costs, prefer !== undefined);
    let best: Path | null = null;
    let bestEnd: Pose = from;
    for (const state of found) {
      const path = search.path(map, from, state);
      const end = path.poses[path.poses.length - 1] ?? from;
      if (best === null || (prefer && prefer(end, bestEnd) < 0)) {
        best = path;
        bestEnd = end;
      }
    }
    return best;
  });
}

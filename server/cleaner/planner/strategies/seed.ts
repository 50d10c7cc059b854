import type { Cell } from "../../../../shared/tiles.js";
import { plan } from "../astar.js";
import { DEFAULT_COSTS } from "../Path.js";
import type { TileMap } from "../TileMap.js";
import type { GoalStrategy, StrategyInput, StrategyOutcome } from "./GoalStrategy.js";
import { RecheckPolicy } from "./RecheckPolicy.js";

/** The first tile in `state` in the order 2018's loadStatus created them: column by column, top to bottom. */
function firstInCreationOrder(map: TileMap, state: "0" | "p"): Cell | null {
  const code = state.charCodeAt(0);
  for (let col = 0; col < map.cols; col++)
    for (let row = 0; row < map.rows; row++)
      if (map.cells.charCodeAt(row * map.cols + col) === code) return { col, row };
  return null;
}

/**
 * The 2018 rule (report §4, establishGoal/1 and findMove/1), kept as the reference the new strategy is
 * measured against: the goal is the first 0 in creation order, else the first p; the path is A* with cost 1
 * per move. No 0 or p left: every t becomes p. The goal cannot be reached even after that: the remaining
 * tiles are given up as inaccessible (overrideCleanStatus) and cleaning is over.
 */
export const seedStrategy: GoalStrategy = {
  name: "seed",
  costs: DEFAULT_COSTS,
  rechecks: new RecheckPolicy(1, 0),
  next(input: StrategyInput): StrategyOutcome {
    const { pose, memory } = input;
    let map = input.map;
    if (memory.gaveUp) return { map, memory, decision: { kind: "done" } };
    let goal = firstInCreationOrder(map, "0") ?? firstInCreationOrder(map, "p");
    if (goal === null && map.cells.includes("t")) {
      map = map.recheckAll();
      goal = firstInCreationOrder(map, "p");
    }
    if (goal === null) return { map, memory, decision: { kind: "done" } };
    let path = plan(map, pose, goal, this.costs);
    if (path === null && map.cells.includes("t")) {
      // "no other tiles 0, or those present are not reachable" (report §2.2.1): recheck, then try again
      map = map.recheckAll();
      path = plan(map, pose, goal, this.costs);
    }
    if (path === null) return { map, memory: { ...memory, gaveUp: true }, decision: { kind: "done" } };
    return { map, memory, decision: { kind: "goal", goal, path } };
  },
};

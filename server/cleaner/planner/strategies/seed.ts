import type { Cell, Pose } from "../../../../shared/tiles.js";
import { plan2018 } from "../astar2018.js";
import type { ObstacleLedger } from "../ObstacleLedger.js";
import { DEFAULT_COSTS, type Path } from "../Path.js";
import { reachable } from "../reachable.js";
import { SearchScratch } from "../SearchScratch.js";
import { TILE_CODE, isWalkableCode, type TileMap } from "../TileMap.js";
import type {
  EndOutcome,
  GoalStrategy,
  StrategyInput,
  StrategyMemory,
  StrategyOutcome,
} from "./GoalStrategy.js";
import { RecheckPolicy } from "./RecheckPolicy.js";
import { restAfterFirst, routeFrom } from "./route.js";
import { routeToEnd } from "./routeToEnd.js";

const { free: ZERO, recheck: SUSPECT } = TILE_CODE;

/**
 * establishGoal/1 with findMove/4's backtracking: the first 0 in the order 2018's loadStatus created the
 * facts (column by column, top to bottom) that A* can reach, else the first reachable p in the order the
 * facts were asserted. A 0 fact is never re-asserted, so its place is its creation place; a p was asserted
 * by recheck/1, in the order its t was (the order of the bumps). Null when no such tile is reachable.
 */
function establishGoal(
  map: TileMap,
  from: Cell,
  ledger: ObstacleLedger,
  scratch: SearchScratch,
): Cell | null {
  const { cols, rows, cells } = map;
  const reach = reachable(map, from, isWalkableCode, scratch);
  for (let col = 0; col < cols; col++)
    for (let row = 0; row < rows; row++) {
      const i = row * cols + col;
      if (reach[i] === 1 && cells.charCodeAt(i) === ZERO) return { col, row };
    }
  let best: Cell | null = null;
  let bestAt = Infinity;
  for (let col = 0; col < cols; col++)
    for (let row = 0; row < rows; row++) {
      const i = row * cols + col;
      const at = ledger.lastBumpAt(i);
      // the p bumped first (then creation order, for p tiles with no bump on record)
      if (reach[i] === 1 && cells.charCodeAt(i) === SUSPECT && (best === null || at < bestAt)) {
        best = { col, row };
        bestAt = at;
      }
    }
  return best;
}

/**
 * The 2018 rule (report §2.2.1 and §4), kept as the faithful baseline the default strategy is measured
 * against; it is not to be made smarter.
 * - The goal is establishGoal/1's: the first reachable 0 in creation order, else the first reachable p.
 * - The path is 2018's own A* (astar2018.ts), and it is driven to its end: 2018 planned again only when the
 *   plan was done or a bump cancelled it, so the route is remembered between moves.
 * - A bumped 0 or 1 becomes t, a bumped p becomes x. When no 0 or p can be reached, every t becomes p; when
 *   none can be reached even then, the rest is given up (overrideCleanStatus) and cleaning is over.
 * - The way to the end-point is planned by the same A* and driven the same way.
 * One instance per session: it owns the searches' memory.
 */
export function seedStrategy(): GoalStrategy {
  const scratch = new SearchScratch();
  const plan = (map: TileMap, from: Pose, goal: Cell): Path | null => plan2018(map, from, goal, scratch);
  return {
    name: "seed",
    costs: DEFAULT_COSTS,
    rechecks: new RecheckPolicy(1, 0),
    // Report §2.2: on a bump "the robot will have to go back to realign with the virtual tiles", and the 2018
    // cleaner always sent that backward move, for the time the forward one had run. Its figures count it
    // (fixed-8x8: 197 moves = 181 + one per each of its 16 bumps). Our sim stops the robot on its tile when
    // furniture sits on the tile border; the backward is then 0 ms, still sent, as 2018 sent it.
    realign: "always",
    next(input: StrategyInput): StrategyOutcome {
      const { pose } = input;
      let { map, memory } = input;
      if (memory.gaveUp) return { map, memory: { ...memory, route: null }, decision: { kind: "done" } };
      const route = routeFrom(memory.route, pose);
      if (route && route.path.moves[0] !== undefined) {
        const decision = { kind: "goal" as const, goal: route.goal, path: route.path };
        return { map, memory: { ...memory, route: restAfterFirst(pose, route.goal, route.path) }, decision };
      }
      for (;;) {
        const goal = establishGoal(map, pose, memory.ledger, scratch);
        const path = goal && plan(map, pose, goal);
        if (goal && path && path.moves.length > 0) {
          const next: StrategyMemory = { ...memory, route: restAfterFirst(pose, goal, path) };
          return { map, memory: next, decision: { kind: "goal", goal, path } };
        }
        if (map.cells.includes("t")) {
          // "no other tiles 0, or those present are not reachable" (report §2.2.1): recheck every t
          map = map.recheckAll();
          continue;
        }
        const left = map.cells.includes("0") || map.cells.includes("p");
        memory = { ...memory, route: null, gaveUp: memory.gaveUp || left };
        return { map, memory, decision: { kind: "done" } };
      }
    },
    toEnd(input: StrategyInput): EndOutcome {
      const { pose, memory } = input;
      const route = routeFrom(memory.route, pose);
      if (route && route.path.moves[0] !== undefined) {
        const decision = { kind: "goal" as const, goal: route.goal, path: route.path };
        return {
          map: input.map,
          memory: { ...memory, route: restAfterFirst(pose, route.goal, route.path) },
          decision,
        };
      }
      const out = routeToEnd(this.rechecks, input, plan);
      const d = out.decision;
      const next = d.kind === "goal" ? restAfterFirst(pose, d.goal, d.path) : null;
      return { map: out.map, memory: { ...memory, route: next }, decision: d };
    },
  };
}

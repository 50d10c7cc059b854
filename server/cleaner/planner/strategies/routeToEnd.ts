import type { Cell } from "../../../../shared/tiles.js";
import { plan } from "../astar.js";
import type { Path } from "../Path.js";
import type { TileMap } from "../TileMap.js";
import type { GoalStrategy, StrategyInput } from "./GoalStrategy.js";

export type EndDecision =
  | { kind: "goal"; goal: Cell; path: Path }
  | { kind: "wait"; until: number }
  /** R-Obstacle: no way to the end-point, even after every suspected tile was re-checked */
  | { kind: "blocked" };

/**
 * The way to the end-point once cleaning is over. When the known map cuts it off, suspected tiles (t) are
 * re-checked under the strategy's policy first: only when none is left is the end-point unreachable.
 */
export function routeToEnd(
  strategy: GoalStrategy,
  input: StrategyInput,
): { map: TileMap; decision: EndDecision } {
  const { pose, memory, now, room } = input;
  let map = input.map;
  for (;;) {
    const path = plan(map, pose, room.end, strategy.costs);
    if (path) return { map, decision: { kind: "goal", goal: room.end, path } };
    const due = strategy.rechecks.recheckDue(map, memory.ledger, now);
    if (due.rechecked === 0)
      return {
        map,
        decision: due.nextDue === null ? { kind: "blocked" } : { kind: "wait", until: due.nextDue },
      };
    map = due.map;
  }
}

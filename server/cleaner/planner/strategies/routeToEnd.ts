import type { Cell, Pose } from "../../../../shared/tiles.js";
import type { Path } from "../Path.js";
import type { TileMap } from "../TileMap.js";
import type { EndDecision, StrategyInput } from "./GoalStrategy.js";
import type { RecheckPolicy } from "./RecheckPolicy.js";

/** Plans a path from a pose to a tile, null when there is none. */
export type Planner = (map: TileMap, from: Pose, goal: Cell) => Path | null;

/**
 * The way to the end-point once cleaning is over. When the known map cuts it off, suspected tiles (t) are
 * re-checked under the strategy's policy first: only when none is left is the end-point unreachable.
 */
export function routeToEnd(
  rechecks: RecheckPolicy,
  input: StrategyInput,
  planner: Planner,
): { map: TileMap; decision: EndDecision } {
  const { pose, memory, now, room } = input;
  let map = input.map;
  for (;;) {
    const path = planner(map, pose, room.end);
    if (path) return { map, decision: { kind: "goal", goal: room.end, path } };
    const due = rechecks.recheckDue(map, memory.ledger, now);
    if (due.rechecked === 0)
      return {
        map,
        decision: due.nextDue === null ? { kind: "blocked" } : { kind: "wait", until: due.nextDue },
      };
    map = due.map;
  }
}

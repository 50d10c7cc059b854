import type { Pose } from "../../../../shared/tiles.js";
import { nearest } from "../nearest.js";
import type { ObstacleLedger } from "../ObstacleLedger.js";
import { DEFAULT_COSTS, type MoveCosts, type Path } from "../Path.js";
import type { TileMap } from "../TileMap.js";
import type { GoalStrategy, StrategyInput, StrategyOutcome } from "./GoalStrategy.js";
import { Lanes } from "./Lanes.js";
import { RecheckPolicy } from "./RecheckPolicy.js";

export interface DefaultStrategyOptions {
  costs?: MoveCosts;
  /** failed rechecks a tile may have before it is x for good (default 3) */
  maxRechecks?: number;
  /** back-off before a bumped tile is re-checked, doubled at each further bump (default 2000 ms) */
  recheckBackoffMs?: number;
}

const ZERO = "0".charCodeAt(0);
const SUSPECT = "p".charCodeAt(0);

function goal(path: Path, pose: Pose, recheck: boolean): StrategyOutcome["decision"] {
  const end = path.poses[path.poses.length - 1] ?? pose;
  return { kind: "goal", goal: { col: end.col, row: end.row }, path, recheck };
}

/** The p tile to re-check: the fewest bumps first (a tile that keeps failing waits), then the nearest. */
function nearestRecheck(map: TileMap, pose: Pose, ledger: ObstacleLedger, costs: MoveCosts): Path | null {
  const levels = new Set<number>();
  for (let i = map.cells.indexOf("p"); i >= 0; i = map.cells.indexOf("p", i + 1)) levels.add(ledger.bumps(i));
  for (const level of [...levels].sort((a, b) => a - b)) {
    const path = nearest(map, pose, (i) => map.cells.charCodeAt(i) === SUSPECT && ledger.bumps(i) === level, costs);
    if (path) return path;
  }
  return null;
}

/**
 * Our strategy. Lanes while the floor around the robot is open; else the nearest 0 by path cost (turns
 * count), only ever through walkable tiles, so a 0 the known map encloses is never a goal. No 0 reachable:
 * re-check suspected tiles (p first, fewest bumps first; then every t whose back-off is over becomes p).
 * Nothing left: done, and the session heads for the end-point.
 */
export function defaultStrategy(options: DefaultStrategyOptions = {}): GoalStrategy {
  const costs = options.costs ?? DEFAULT_COSTS;
  const rechecks = new RecheckPolicy(options.maxRechecks ?? 3, options.recheckBackoffMs ?? 2000);
  return {
    name: "default",
    costs,
    rechecks,
    next(input: StrategyInput): StrategyOutcome {
      const { pose, memory, now } = input;
      const lanes = Lanes.forRoom(input.room);
      let map = input.map;
      for (;;) {
        const cells = map.cells;
        const clean = lanes.step(map, pose, costs) ?? nearest(map, pose, (i) => cells.charCodeAt(i) === ZERO, costs);
        if (clean) return { map, memory, decision: goal(clean, pose, false) };
        const recheck = nearestRecheck(map, pose, memory.ledger, costs);
        if (recheck) return { map, memory, decision: goal(recheck, pose, true) };
        const due = rechecks.recheckDue(map, memory.ledger, now);
        if (due.rechecked === 0)
          return { map, memory, decision: due.nextDue === null ? { kind: "done" } : { kind: "wait", until: due.nextDue } };
        map = due.map;
      }
    },
  };
}

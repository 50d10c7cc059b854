import { FACING_DELTA } from "../../../../shared/tiles.js";
import { plan } from "../astar.js";
import { nearest } from "../nearest.js";
import { DEFAULT_COSTS, type MoveCosts } from "../Path.js";
import { reachable } from "../reachable.js";
import type { GoalStrategy, StrategyDecision, StrategyInput, StrategyOutcome } from "./GoalStrategy.js";
import { RecheckPolicy } from "./RecheckPolicy.js";
import { routeToEnd } from "./routeToEnd.js";

export interface DefaultStrategyOptions {
  /** default: 1 per move, 2 extra for driving onto a suspected tile (so paths go round it) */
  costs?: MoveCosts;
  /** failed rechecks a tile may have before it is x for good (default 3) */
  maxRechecks?: number;
  /** wait before a bumped tile is re-checked, doubled at each further bump (default 1000 ms) */
  recheckBackoffMs?: number;
  /** extra cost per uncleaned neighbour of a goal: the edge of the uncleaned area first (default 0.5) */
  edgePenalty?: number;
  /** extra cost of a recheck goal over a 0 goal: other work first (default 4) */
  recheckPenalty?: number;
  /**
   * extra cost of a recheck goal per tile it lies nearer the end-point than END_HORIZON tiles, so that the
   * rechecks end near it (default 0.5)
   */
  towardEnd?: number;
}

const ZERO = "0".charCodeAt(0);
const CLEAN = "1".charCodeAt(0);
const SUSPECT = "p".charCodeAt(0);
/** Rechecks within this many tiles of the end-point come last. Bounded, so a search never runs far past
 * the nearest goal: every score is within recheckPenalty + towardEnd × END_HORIZON of its path cost. */
const END_HORIZON = 16;

/**
 * Our strategy, measured against the seed in tests/unit/server/cleaner/session/strategyMoves.test.ts.
 * 1. Straight on while the tile ahead is 0: lanes, and no search at all for most moves.
 * 2. Else the cheapest goal by path cost, turns included (one Dijkstra): a 0 tile reachable through known
 *    free tiles, never one the known map encloses, preferring tiles on the edge of the uncleaned area so
 *    that no stray tile is left behind (in an empty room the lanes wind inward, a spiral); or a p tile
 *    being re-checked, at a small extra cost so that cleaning comes first, far ones from the end-point
 *    first so that the last recheck leaves the robot near it.
 * 3. A bumped tile (t) becomes p again once its back-off is over. When no 0 is left and the robot faces a
 *    t tile, it waits for that back-off where it stands and tries again: a recheck then costs one move,
 *    not a trip back (waiting costs time, not moves). A tile whose last recheck fails is x for good.
 * 4. Nothing left: done, unless suspected tiles are still backing off (wait for the first of them).
 */
export function defaultStrategy(options: DefaultStrategyOptions = {}): GoalStrategy {
  const costs = options.costs ?? { ...DEFAULT_COSTS, suspect: 2 };
  const rechecks = new RecheckPolicy(options.maxRechecks ?? 3, options.recheckBackoffMs ?? 1000);
  const edgePenalty = options.edgePenalty ?? 0.5;
  const recheckPenalty = options.recheckPenalty ?? 4;
  const towardEnd = options.towardEnd ?? 0.5;
  return {
    name: "default",
    costs,
    rechecks,
    next(input: StrategyInput): StrategyOutcome {
      const { pose, memory, now } = input;
      const { map, nextDue } = rechecks.recheckDue(input.map, memory.ledger, now);
      const out = (decision: StrategyDecision): StrategyOutcome => ({ map, memory, decision });
      const { cols, cells } = map;
      const { dc, dr } = FACING_DELTA[pose.facing];
      const ahead = { col: pose.col + dc, row: pose.row + dr };
      const aheadState = map.contains(ahead) ? map.get(ahead) : null;
      if (aheadState === "0") {
        const path = { moves: ["w" as const], poses: [{ ...pose, ...ahead }], cost: costs.forward };
        return out({ kind: "goal", goal: ahead, path });
      }
      // a 0 behind suspected tiles is not known to be reachable: it waits for their rechecks
      const known = reachable(map, pose, (code) => code === ZERO || code === CLEAN);
      let zeros = 0;
      for (let i = cells.indexOf("0"); i >= 0 && zeros === 0; i = cells.indexOf("0", i + 1))
        zeros += known[i] ?? 0;
      if (zeros === 0 && aheadState === "t")
        return out({ kind: "wait", until: rechecks.dueAt(memory.ledger, map.index(ahead)) });
      const { end } = input.room;
      const path = nearest(
        map,
        pose,
        (i, g) => {
          const code = cells.charCodeAt(i);
          const col = i % cols;
          const row = (i / cols) | 0;
          if (code === SUSPECT) {
            const toEnd = Math.abs(col - end.col) + Math.abs(row - end.row);
            return g + recheckPenalty + towardEnd * Math.max(0, END_HORIZON - toEnd);
          }
          if (code !== ZERO || known[i] !== 1) return Infinity;
          let open = 0;
          if (col > 0 && cells.charCodeAt(i - 1) === ZERO) open++;
          if (col < cols - 1 && cells.charCodeAt(i + 1) === ZERO) open++;
          if (cells.charCodeAt(i - cols) === ZERO) open++;
          if (cells.charCodeAt(i + cols) === ZERO) open++;
          return g + edgePenalty * open;
        },
        costs,
      );
      const last = path?.poses[path.poses.length - 1];
      if (path && last) return out({ kind: "goal", goal: { col: last.col, row: last.row }, path });
      return out(nextDue === null ? { kind: "done" } : { kind: "wait", until: nextDue });
    },
    toEnd(input: StrategyInput) {
      const out = routeToEnd(rechecks, input, (map, from, goal) => plan(map, from, goal, costs));
      return { ...out, memory: input.memory };
    },
  };
}

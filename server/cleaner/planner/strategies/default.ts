import type { RoomInfo } from "../../../../shared/scene.js";
import {
  FACING_DELTA,
  FACINGS,
  turnLeft,
  turnRight,
  type Cell,
  type Facing,
  type Pose,
} from "../../../../shared/tiles.js";
import { plan } from "../astar.js";
import { nearest } from "../nearest.js";
import { DEFAULT_COSTS, type MoveCosts } from "../Path.js";
import { reachable } from "../reachable.js";
import type {
  EndOutcome,
  GoalStrategy,
  StrategyDecision,
  StrategyInput,
  StrategyOutcome,
} from "./GoalStrategy.js";
import { planLanes } from "./lanePlan.js";
import { RecheckPolicy } from "./RecheckPolicy.js";
import { routeToEnd } from "./routeToEnd.js";

export interface DefaultStrategyOptions {
  /**
   * default: 1 per move, 2 extra for driving onto a suspected tile (so paths go round it), and backward
   * moves (a way back along a lane needs no turning round)
   */
  costs?: MoveCosts;
  /** failed rechecks a tile may have before it is x for good (default 3) */
  maxRechecks?: number;
  /** wait before a bumped tile is re-checked, doubled at each failed recheck (default 1000 ms) */
  recheckBackoffMs?: number;
  /** RecheckOptions.fixedAfterMs: how long an object must stay to count as fixed (default 20 s) */
  fixedAfterMs?: number;
  /** extra cost per uncleaned neighbour of a goal: the edge of the uncleaned area first (default 0.5) */
  edgePenalty?: number;
  /** extra cost per lane a goal lies beyond the first lane with an uncleaned tile (default 1) */
  lanePenalty?: number;
  /** extra cost of arriving at a goal across the lanes, not along them (default 1) */
  crossPenalty?: number;
  /** extra cost of a recheck goal over a 0 goal: cleaning first, unless the recheck is close (default 1) */
  recheckPenalty?: number;
  /**
   * extra cost of every goal but a neighbour of the end-point next to the robot (default 2): those are the
   * ways to the end-point, so passing by, the robot looks whether they are open (R-Obstacle: an end-point
   * found cut off early spares coming back to prove it)
   */
  endBonus?: number;
  /**
   * extra cost of the end-point itself as a goal (default 6): the robot ends the run there, so the sweep
   * leaves it for last rather than turning into it and having to sweep away from it
   */
  endTilePenalty?: number;
}

const ZERO = "0".charCodeAt(0);
const CLEAN = "1".charCodeAt(0);
const SUSPECT = "p".charCodeAt(0);

/** One move forward onto `ahead`, the tile in front of the robot. */
function straightOn(pose: Pose, ahead: Cell, cost: number): StrategyDecision {
  return { kind: "goal", goal: ahead, path: { moves: ["w"], poses: [{ ...pose, ...ahead }], cost } };
}

/** The tiles left and right of the robot, with the turn that faces each and the heading after it. */
function sides(pose: Pose): Array<Cell & { turn: "a" | "d"; facing: Facing }> {
  return (["a", "d"] as const).map((turn) => {
    const facing = turn === "a" ? turnLeft(pose.facing) : turnRight(pose.facing);
    const { dc, dr } = FACING_DELTA[facing];
    return { col: pose.col + dc, row: pose.row + dr, turn, facing };
  });
}

/** The turns from heading `from` to heading `to` (0..3 for n e s w): 0, 1 or 2. */
function turnsBetween(from: number, to: number): number {
  const d = (to - from + 4) % 4;
  return d === 0 ? 0 : d === 2 ? 2 : 1;
}

export interface Lanes {
  /** "col": lanes along the columns (the robot drives n/s), "row": along the rows */
  axis: "col" | "row";
  /** +1: the sweep goes from lane 0 toward the last lane; -1: the other way */
  sweep: 1 | -1;
}

/**
 * The lane axis that sweeps the empty room the cheapest, start to end-point: lanes along the columns
 * ("col", the robot drives n/s) or along the rows ("row"). The sweep starts in the robot's lane toward the
 * lane's far end and moves lane by lane away from the robot; a lane change is two turns and a step; then
 * the way from the last lane's end to the end-point. On a tie, columns (2018's order).
 */
export function laneAxis(room: RoomInfo): Lanes {
  const { cols, rows, robot, end } = room;
  const facing = FACINGS.indexOf(robot.facing);
  const sweepOf = (axis: Lanes["axis"]): 1 | -1 =>
    (axis === "col" ? robot.col < cols / 2 : robot.row < rows / 2) ? 1 : -1;
  const cost = (axis: Lanes["axis"]): number => {
    const lanes = axis === "col" ? cols : rows;
    const length = axis === "col" ? rows : cols;
    const across = axis === "col" ? robot.col : robot.row;
    const along = axis === "col" ? robot.row : robot.col;
    // headings along the lane: toward its far end first (s or e), or back (n or w)
    const forth = axis === "col" ? 2 : 1;
    const back = axis === "col" ? 0 : 3;
    const first = along < length / 2 ? forth : back;
    const lastLane = sweepOf(axis) > 0 ? lanes - 1 : 0;
    const swept = Math.abs(lastLane - across) + 1;
    const lastHeading = swept % 2 === 1 ? first : first === forth ? back : forth;
    const lastAlong = lastHeading === forth ? length - 1 : 0;
    const endAlong = axis === "col" ? end.row : end.col;
    const endAcross = axis === "col" ? end.col : end.row;
    const goBack = Math.abs(lastAlong - endAlong);
    const sideways = Math.abs(lastLane - endAcross);
    // back along the last lane: turn round; then sideways: one more turn
    const backTurns = (goBack > 0 ? 2 : 0) + (sideways > 0 ? 1 : 0);
    return (
      turnsBetween(facing, first) + swept * (length - 1) + (swept - 1) * 3 + goBack + sideways + backTurns
    );
  };
  const axis = cost("row") < cost("col") ? "row" : "col";
  return { axis, sweep: sweepOf(axis) };
}

/**
 * Our strategy, measured against the 2018 seed in tests/unit/server/cleaner/session/strategyMoves.test.ts
 * and on generated rooms in tests/unit/server/cleaner/session/generatedRooms.test.ts.
 * 1. Lanes (boustrophedon) along the axis that sweeps the empty room the cheapest from the start to the
 *    end-point (laneAxis): straight on along a lane while the tile ahead is 0, with no search at all.
 * 2. Else the cheapest goal by path cost, turns included (one Dijkstra), plus penalties: per lane beyond
 *    the first lane that still has a 0 (the sweep goes lane by lane, so it ends at the far side, near the
 *    end-point), for arriving across the lanes, and per uncleaned neighbour (no stray tile left behind). A
 *    goal is a 0 reachable through known free tiles (never one the known map encloses, nor one behind
 *    suspects), or a p being re-checked, dearer than cleaning unless it is close.
 * 3. Obstacles are learnt per object (RecheckPolicy, fixedAfterMs): facing a suspect of an object it has
 *    just met, the robot waits where it stands until the object's next recheck is due and tries again
 *    (time, not moves), so a table costs its two rechecks and no trip back, and a ball that rolled away is
 *    found gone; facing a due suspect, it re-checks it at once. An object found fixed makes all its tiles x
 *    (and the tiles between, which are then never bumped); one seen to move keeps per-tile rechecks with
 *    back-off, and a tile it keeps blocking is given up as t, never x.
 * 4. Nothing left: done, unless suspected tiles are still backing off (wait for the first of them), or only
 *    suspects are left and one is ahead (wait for it where the robot stands: a move saved).
 */
export function defaultStrategy(options: DefaultStrategyOptions = {}): GoalStrategy {
  const costs = options.costs ?? { ...DEFAULT_COSTS, suspect: 2, backward: 1, backwardUnknown: 1 };
  const rechecks = new RecheckPolicy(options.maxRechecks ?? 3, options.recheckBackoffMs ?? 1000, {
    fixedAfterMs: options.fixedAfterMs ?? 20_000,
  });
  const edgePenalty = options.edgePenalty ?? 0.5;
  const lanePenalty = options.lanePenalty ?? 1;
  const crossPenalty = options.crossPenalty ?? 1;
  const recheckPenalty = options.recheckPenalty ?? 1;
  const endBonus = options.endBonus ?? 2;
  const endTilePenalty = options.endTilePenalty ?? 6;
  return {
    name: "default",
    costs,
    rechecks,
    // a robot still on its tile is aligned with the tiles: backing up would be a move for nothing
    realign: "moved",
    next(input: StrategyInput): StrategyOutcome {
      const { pose, now } = input;
      const seen = rechecks.observe(input.map, input.memory.ledger, pose);
      const lanes = input.memory.lanes ?? planLanes(input.room, pose);
      const memory = { ...input.memory, ledger: seen.ledger, lanes };
      const { map, nextDue } = rechecks.recheckDue(seen.map, memory.ledger, now);
      const out = (decision: StrategyDecision): StrategyOutcome => ({ map, memory, decision });
      const { cols, rows, cells } = map;
      const { axis, rank } = lanes;
      const vertical = axis === "col";
      const { dc, dr } = FACING_DELTA[pose.facing];
      const ahead = { col: pose.col + dc, row: pose.row + dr };
      const aheadState = map.contains(ahead) ? map.get(ahead) : null;
      const alongLane = vertical === (pose.facing === "n" || pose.facing === "s");
      const { end } = input.room;
      const nextToEnd = (col: number, row: number): boolean =>
        Math.abs(col - end.col) + Math.abs(row - end.row) === 1;
      if (aheadState === "p") return out(straightOn(pose, ahead, costs.forward));
      // a due suspect beside the robot is re-checked now: a turn and a move, where coming back for it once
      // the robot has swept on costs a trip
      for (const side of sides(pose))
        if (map.contains(side) && map.get(side) === "p")
          return out({
            kind: "goal",
            goal: side,
            path: {
              moves: [side.turn, "w"],
              poses: [
                { ...pose, facing: side.facing },
                { col: side.col, row: side.row, facing: side.facing },
              ],
              cost: costs.turn + costs.forward + (costs.suspect ?? 0),
            },
          });
      // a way to the end-point next to the robot is looked at first, ahead or behind: passing by, one move
      // tells whether it is open (R-Obstacle), where coming back later to find out costs many
      const behind = { col: pose.col - dc, row: pose.row - dr };
      const behindState = map.contains(behind) ? map.get(behind) : null;
      const probeBehind =
        costs.backward !== undefined && behindState === "0" && nextToEnd(behind.col, behind.row);
      if (probeBehind && !(aheadState === "0" && nextToEnd(ahead.col, ahead.row))) {
        const path = { moves: ["s" as const], poses: [{ ...pose, ...behind }], cost: costs.backward };
        return out({ kind: "goal", goal: behind, path });
      }
      if (aheadState === "0" && (alongLane || nextToEnd(ahead.col, ahead.row)))
        // on along the lane (or a look at a way to the end-point): one move, no search
        return out(straightOn(pose, ahead, costs.forward));
      if (aheadState === "t") {
        const { ledger } = memory;
        const obj = ledger.objectAtTile(map.index(ahead));
        const due = rechecks.dueAt(ledger, map.index(ahead));
        // an object just met: wait here for its recheck rather than come back for it; a moving one in the
        // lane too (a wait costs time, no moves; a way round costs moves and leaves the tile for later)
        if (obj && !obj.fixed && (!obj.moving || (alongLane && due < Infinity)))
          return out({ kind: "wait", until: due });
      }
      // a 0 behind suspected tiles is not known to be reachable: it waits for their rechecks
      const known = reachable(map, pose, (code) => code === ZERO || code === CLEAN);
      // the first lane in the sweep's order that still has a reachable 0
      let firstLane = Infinity;
      for (let i = cells.indexOf("0"); i >= 0; i = cells.indexOf("0", i + 1))
        if (known[i] === 1) firstLane = Math.min(firstLane, rank[i] as number);
      const aheadDue = aheadState === "t" ? rechecks.dueAt(memory.ledger, map.index(ahead)) : Infinity;
      if (firstLane === Infinity && aheadDue < Infinity) return out({ kind: "wait", until: aheadDue });

      const path = nearest(
        map,
        pose,
        (i, g, f) => {
          const code = cells.charCodeAt(i);
          if (code === SUSPECT) return g + recheckPenalty;
          if (code !== ZERO || known[i] !== 1) return Infinity;
          const col = i % cols;
          const row = (i / cols) | 0;
          let open = 0;
          if (col > 0 && cells.charCodeAt(i - 1) === ZERO) open++;
          if (col < cols - 1 && cells.charCodeAt(i + 1) === ZERO) open++;
          if (row > 0 && cells.charCodeAt(i - cols) === ZERO) open++;
          if (row < rows - 1 && cells.charCodeAt(i + cols) === ZERO) open++;
          const lane = rank[i] as number;
          const across = vertical !== (f === 0 || f === 2);
          return (
            g +
            edgePenalty * open +
            lanePenalty * (lane - firstLane) +
            (across ? crossPenalty : 0) +
            (g <= costs.forward + costs.turn && nextToEnd(col, row) ? 0 : endBonus) +
            (col === end.col && row === end.row ? endTilePenalty : 0)
          );
        },
        costs,
      );
      const last = path?.poses[path.poses.length - 1];
      if (path && last) return out({ kind: "goal", goal: { col: last.col, row: last.row }, path });
      return out(nextDue === null ? { kind: "done" } : { kind: "wait", until: nextDue });
    },
    toEnd(input: StrategyInput): EndOutcome {
      const seen = rechecks.observe(input.map, input.memory.ledger, input.pose);
      const memory = { ...input.memory, ledger: seen.ledger };
      const out = routeToEnd(rechecks, { ...input, map: seen.map, memory }, (map, from, goal) =>
        plan(map, from, goal, costs),
      );
      return { ...out, memory };
    },
  };
}

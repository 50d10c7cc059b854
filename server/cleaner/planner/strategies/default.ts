import { FACING_DELTA, reverse } from "../../../../shared/tiles.js";
import { plan } from "../astar.js";
import { nearest } from "../nearest.js";
import { DEFAULT_COSTS, type MoveCosts } from "../Path.js";
import { TILE_MS } from "../../../../shared/robot.js";
import { reachable } from "../reachable.js";
import { SearchScratch } from "../SearchScratch.js";
import { TILE_CODE, type TileMap } from "../TileMap.js";
import type {
  EndOutcome,
  GoalStrategy,
  StrategyDecision,
  StrategyInput,
  StrategyMemory,
  StrategyOutcome,
} from "./GoalStrategy.js";
import { followTour, tourGoesAhead } from "../coverage/followTour.js";
import { goalScore, type GoalPenalties } from "./goalScore.js";
import { planLanes, type LanePlan } from "./lanePlan.js";
import { nextToRobot } from "./nextToRobot.js";
import { backwardFirst } from "./backwardFirst.js";
import { farEnd, farEndGrid } from "./farEnd.js";
import { recedingMoverClearsAt } from "./recedingMover.js";
import { RecheckPolicy } from "./RecheckPolicy.js";
import { routeToEnd } from "./routeToEnd.js";
import { endgameGoal } from "./endgameGoal.js";
import { closeCall } from "./closeCall.js";
import { Rollout } from "./rollout.js";

/** the endgame (endgameGoal): the rules' goal and the best goals of 3 other cells compared by a rollout ... */
const ROLL_K = 4;
/** ... once at most 30 reachable 0s are left ... */
const ROLL_LEFT = 30;
/**
 * ... within this many search states per decision: a count, never a time, so moves are the same on any
 * machine. About 1 ms on a busy 2-core EPYC (0.15 to 0.35 µs a state), half the planner's 2 ms per call
 * (p99), the rest left for the decision's own searches; it cuts the endgame short in large rooms, where
 * the goals left are far apart (furnished-50x50's decisions wanted 13,000 states at the median)
 */
const ROLL_BUDGET = 4000;
/**
 * ... and another goal is taken when its rollout saves more than 3 moves (rooms 1-100 median ×1.4177, mean
 * ×1.4561 against ×1.4578 taking any saving; rooms 101-300 mean ×1.4831 against ×1.4880; ball rooms mean
 * ×1.4964 against ×1.4998)
 */
const ROLL_MARGIN = 3;
/**
 * ... or more than 6 once an object has been seen to move: the rollout plays the rules as if the room held
 * only what stays (a ball's tiles are free again by the time the rules search for a goal), so a saving of a
 * jump to another cell is less sure with a ball rolling across the way. Ball rooms 1-100 median ×1.4451
 * (the same), mean ×1.4804 → ×1.4776, rooms 101-300 ×1.4643 → ×1.4548, mean ×1.5105 → ×1.5039, against no
 * rollout at all once anything moved; with the margin of 3 rooms 1-100 got worse (×1.4502, ×1.4827) and
 * rooms 101-300 better (×1.4548, ×1.5032). Furnished rooms, where nothing moves, gain nothing from 6
 * (median ×1.4089 → ×1.4124): docs/performance.md, "A ball on first runs"
 */
const ROLL_MARGIN_MOVING = 6;

/**
 * Before the endgame, a close call of the rules (the runner-up goal scores within 0.5 of theirs: a tie, or
 * an uncleaned neighbour more) is settled by a rollout of each (closeCall.ts, within ROLL_BUDGET states),
 * the runner-up taken when it saves more than 1 move ...
 */
const CLOSE_TIE = 0.5;
const CLOSE_MARGIN = 1;
/**
 * ... once at most this many reachable 0s are left: ROLL_BUDGET's states seldom cover both rollouts of more,
 * but the rules' rollout is mostly remembered from the decision before (Rollout.cost's `remember`). With it,
 * 400 against 150: rooms 1-100 42,997 → 42,961 moves, 101-300 87,246 → 87,078, 301-500 87,072 → 86,866;
 * without it 400 lost (rooms 1-100 43,047 against 43,039); no gate at all put furnished-50x50's planner p99
 * at 2.5 ms (docs/performance.md, "First runs: close calls settled by a rollout")
 */
const CLOSE_LEFT = 400;
/**
 * ... while at most this share of the tiles the robot knows (cleaned or blocked) is blocked: the rollout
 * takes every tile not met yet for floor, a guess that fails in a room ringed and crossed by walls
 * (br-2018: 139 moves, 184 to 192 with the close call at every share from 0.3 up)
 */
const CLOSE_BLOCKED = 0.2;

/** The share of the tiles known (cleaned, or blocked: x, t, p) that are blocked. */
function blockedShare(map: TileMap): number {
  const { codes } = map;
  let blocked = 0;
  let clean = 0;
  for (const code of codes) {
    if (code === CLEAN) clean++;
    else if (code === BLOCKED || code === SUSPECT || code === RECHECK) blocked++;
  }
  return blocked / Math.max(1, blocked + clean);
}

/** Whether at most `n` 0s are left that known free tiles lead to. */
function zerosAtMost(map: TileMap, known: Uint8Array, n: number): boolean {
  const { cells } = map;
  let left = 0;
  for (let i = cells.indexOf("0"); i >= 0; i = cells.indexOf("0", i + 1))
    if (known[i] === 1 && ++left > n) return false;
  return true;
}

export interface DefaultStrategyOptions {
  /**
   * default: 1 per move, 2 extra for driving onto a suspected tile (so paths go round it), and backward
   * moves (a way back along a lane needs no turning round)
   */
  costs?: MoveCosts;
  /** backward moves onto uncleaned tiles (default true); false keeps reversing to cleaned tiles */
  reverseIntoUnknown?: boolean;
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
  /**
   * lanePenalty counts lanes from the first lane in the sweep's order with an uncleaned tile within this
   * many tiles of the robot (Manhattan; default 16), or anywhere when none is that near: a piece of an early
   * lane left behind furniture across the room no longer sets the rank every nearer goal pays for
   * (docs/performance.md, "First runs: the lane rank's reach")
   */
  laneReach?: number;
  /**
   * the lanes lanePenalty is counted for at most (default 2): a goal three or more lanes on from the first
   * lane costs no more than one two lanes on, so the nearest of them is taken rather than a trip back
   * across the room for the next lane in the sweep's order (docs/performance.md, "A cap on the lane penalty")
   */
  laneCap?: number;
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
  /**
   * When to plan the whole remaining route (coverage/coverageTour.ts) instead of one goal at a time: "known"
   * when the run began on a saved map; "learnt" as well on a first run, once LEARNT_SHARE of the tiles not
   * known to be blocked are clean: a tour over the map learnt so far (tiles not met yet taken as free),
   * planned anew whenever it cannot be followed (docs/performance.md, "When it is used": not better than
   * the goal-by-goal rules on the generated rooms, so not the default); "off" never (default "known")
   */
  tour?: "known" | "learnt" | "off";
  /**
   * settle the rules' close calls before the endgame by a rollout of the goal and of the runner-up
   * (closeCall.ts; default true): false leaves them to the search's order
   */
  closeCalls?: boolean;
  /** ms of a one-tile forward move (the session's tileMs), to tell how fast a moving object rolls away */
  tileMs?: number;
}

/** tour "learnt": the share of the 0 and 1 tiles that must be 1 before a first run follows a tour */
const LEARNT_SHARE = 0.6;
/** tour "learnt": local-search moves per decomposition of each plan (a fifth of a known map's: one per bump) */
const LEARNT_BUDGET = 10_000;

const { free: ZERO, clean: CLEAN, obstacle: BLOCKED, suspect: SUSPECT, recheck: RECHECK } = TILE_CODE;

/**
 * Decisions on an unchanged map, per tile of the room, after which the goal chosen is kept until it is
 * reached. A run that makes progress changes the map within a drive across the room (a tile cleaned, a bump
 * learnt, a recheck due): at most about two moves a tile, and a wait or two for a mover on the way. Goals
 * chosen afresh at every move can still go round: a goal's score depends on where the robot stands (the
 * lane rank's reach, the far-end deferral), so two goals may each look better from the way to the other
 * (seen in rooms with settings near the defaults; never in the bench's rooms with them). Then the map
 * stops changing, and after this many decisions the robot drives the next goal to its end.
 */
const STALL_PER_TILE = 3;
const STALL_SLACK = 30;

/** The stall count after a decision on `cells`: one more while the map is the same, else from 0. */
function stallAfter(stall: StrategyMemory["stall"], cells: string): NonNullable<StrategyMemory["stall"]> {
  return stall && stall.cells === cells ? { cells, decisions: stall.decisions + 1 } : { cells, decisions: 0 };
}

/** Whether at least `share` of the tiles not known to be blocked (0 and 1) are cleaned. */
function cleanedAtLeast(map: TileMap, share: number): boolean {
  const { cells } = map;
  let zero = 0;
  let clean = 0;
  for (let i = 0; i < cells.length; i++) {
    const code = cells.charCodeAt(i);
    if (code === ZERO) zero++;
    else if (code === CLEAN) clean++;
  }
  return clean >= share * (zero + clean);
}

/** Whether a 0 is left that known free tiles lead to. */
function hasKnownZero(map: TileMap, known: Uint8Array): boolean {
  return !zerosAtMost(map, known, 0);
}

/**
 * Our strategy, measured against the 2018 seed in tests/unit/server/cleaner/session/strategyMoves.test.ts,
 * on generated rooms in tests/unit/server/cleaner/session/generatedRooms.test.ts, and by `npm run bench`.
 * 1. Lanes (boustrophedon) in the order that sweeps the empty room the cheapest from the robot's pose at
 *    START to the end-point (planLanes: either axis, a middle start sweeps one side, then the other).
 * 2. Rules about the tiles next to the robot first, with no search (nextToRobot): re-check a due suspect
 *    ahead or beside, look at an uncleaned way to the end-point ahead or behind, straight on along the
 *    lane, wait where it stands for the recheck of an object just met or a moving one.
 * 3. Else the goal with the lowest score (goalScore, one Dijkstra): path cost, turns included, with
 *    backward moves over cleaned tiles (and, dearer, onto uncleaned ones: what is behind is not known),
 *    plus penalties for lanes beyond the first one with a 0 (near the robot, if one is), for arriving
 *    across the lanes, per uncleaned neighbour (no stray tile left behind), for a goal that is not an
 *    end-point neighbour next to the robot, and for the end-point itself (the run ends there anyway).
 * 4. Obstacles are learnt per object (RecheckPolicy): furniture met on the tile grid at two places is fixed
 *    at once, on the grid at one place after one recheck, off the grid after maxRechecks spread over
 *    fixedAfterMs; an object found fixed makes all its tiles x (and the tiles between, never bumped); one
 *    seen to move keeps per-tile rechecks with back-off, and a tile it keeps blocking is given up as t,
 *    never x. A bump part-way into a tile leaves the robot there: it waits and resumes the move, and backs
 *    up only before a turn (session/driveOn.ts): a move backward goes from where it stands, and a plan that
 *    starts with one wins when it ranks better with the back-up counted (backwardFirst).
 * 5. Nothing left: done, unless suspected tiles are still backing off (wait for the first of them), or only
 *    suspects are left and one is ahead (wait for it where the robot stands: a move saved).
 */
export function defaultStrategy(options: DefaultStrategyOptions = {}): GoalStrategy {
  const costs = options.costs ?? {
    ...DEFAULT_COSTS,
    suspect: 2,
    backward: 1,
    ...(options.reverseIntoUnknown === false ? {} : { backwardUnknown: 1 }),
  };
  // the searches' memory, reused from one decision to the next of this strategy's session
  const scratch = new SearchScratch();
  // the endgame rollouts' believed map and budget, reused likewise
  const rollout = new Rollout();
  const fixedAfterMs = options.fixedAfterMs ?? 20_000;
  const rechecks = new RecheckPolicy(options.maxRechecks ?? 3, options.recheckBackoffMs ?? 1000, {
    fixedAfterMs,
  });
  const tileMs = options.tileMs ?? TILE_MS;
  const tourMode = options.tour ?? "known";
  const closeCalls = options.closeCalls ?? true;
  const penalties: GoalPenalties = {
    edge: options.edgePenalty ?? 0.5,
    lane: options.lanePenalty ?? 1,
    laneReach: options.laneReach ?? 16,
    laneCap: options.laneCap ?? 2,
    cross: options.crossPenalty ?? 1,
    recheck: options.recheckPenalty ?? 1,
    endBonus: options.endBonus ?? 2,
    endTile: options.endTilePenalty ?? 6,
    nearby: costs.forward + costs.turn,
  };
  return {
    name: "default",
    costs,
    rechecks,
    // a robot still on its tile is aligned with the tiles: backing up would be a move for nothing
    realign: "moved",
    next(input: StrategyInput): StrategyOutcome {
      const { pose, now } = input;
      // the robot's own tile is clean (the session visits it before asking; a caller that did not is helped)
      const seen = rechecks.observe(input.map.visit(pose), input.memory.ledger, pose);
      const lanes = input.memory.lanes ?? planLanes(input.room, pose);
      const mapKnown = input.memory.mapKnown ?? input.map.cells.includes("x");
      const stall = stallAfter(input.memory.stall, seen.map.cells);
      let memory = { ...input.memory, ledger: seen.ledger, lanes, mapKnown, stall };
      const { map, nextDue } = rechecks.recheckDue(seen.map, memory.ledger, now);
      const { ledger } = memory;
      // a forward (or backward) move into the way of a moving object rolling on ahead (behind) waits until it
      // has passed the tile (its rolling extrapolated as long as an object must stay to count as fixed: it may
      // turn). Backward too: a robot backing along a ball's row met it at every tile (room 164, +30 moves)
      const held = (decision: StrategyDecision): StrategyDecision | null => {
        const move = decision.kind === "goal" ? decision.path.moves[0] : undefined;
        if (move !== "w" && move !== "s") return null;
        // going backward, the robot's back is its front: the object rolls on along the way it backs
        const facing = move === "w" ? pose.facing : reverse(pose.facing);
        const clear = recedingMoverClearsAt(ledger, map.cols, { ...pose, facing }, now, tileMs, fixedAfterMs);
        return clear !== null && clear > now ? { kind: "wait", until: Math.ceil(clear) } : null;
      };
      const out = (decision: StrategyDecision): StrategyOutcome => ({
        map,
        memory,
        decision: held(decision) ?? decision,
      });
      const { end } = input.room;
      const alongLane = (lanes.axis === "col") === (pose.facing === "n" || pose.facing === "s");
      // the whole route when the run began on a known map, suspects or not: a moving object in the tour's
      // way is waited for where the robot stands (nextToRobot), a tile given up is gone round by a repair.
      // Yielding to the goal-by-goal rules while a suspect was on the map cost more: 421 moves over the
      // static rooms on 40 generated ball rooms with the map, against 177 (mobile-8x8 103 against 89).
      // tour "learnt": a first run follows a tour too, once most of the room is clean (planned earlier, on
      // guesses, it made first runs longer: median ×1.49 of the bound against ×1.46), planned anew whenever
      // it cannot be followed
      const learning = tourMode === "learnt" && !mapKnown && cleanedAtLeast(map, LEARNT_SHARE);
      const touring = learning || (tourMode !== "off" && mapKnown);
      // touring, "along the lane" is where the tour goes next: a moving object in its way is waited for
      const onLane = touring ? tourGoesAhead(memory.tour, pose) : alongLane;
      const { partway } = input;
      const near = nextToRobot({
        map,
        ledger,
        pose,
        end,
        alongLane: onLane,
        costs,
        rechecks,
        touring,
        partway,
      });
      if (near) return out(near);
      if (touring) {
        const step = followTour(
          memory.tour,
          map,
          pose,
          end,
          learning
            ? { backwardOntoUncleaned: true, replan: true, budget: LEARNT_BUDGET }
            : { backwardOntoUncleaned: mapKnown },
        );
        if (step) {
          const decision: StrategyDecision = { kind: "goal", goal: step.leg.goal, path: step.leg.path };
          const wait = held(decision);
          return wait
            ? { map, memory, decision: wait }
            : { map, memory: { ...memory, tour: step.progress }, decision };
        }
      }
      // a 0 behind suspected tiles is not known to be reachable: it waits for their rechecks
      const known = reachable(map, pose, (code) => code === ZERO || code === CLEAN, scratch);
      // only suspects are left: one ahead is waited for where the robot stands, not driven away from
      const { dc, dr } = FACING_DELTA[pose.facing];
      const ahead = { col: pose.col + dc, row: pose.row + dr };
      if (map.contains(ahead) && map.get(ahead) === "t" && !hasKnownZero(map, known)) {
        const due = rechecks.dueAt(ledger, map.index(ahead));
        if (due < Infinity) return out({ kind: "wait", until: due });
      }
      // the rules' goal score with a lane plan: the run's, or (the endgame's relane) one planned anew
      const scoreWith = (plan: LanePlan) =>
        farEnd(map, ledger, plan.axis, goalScore(map, known, plan, end, penalties, pose));
      const score = scoreWith(lanes);
      let target: number | null = null;
      const kept = memory.target;
      let found: ReturnType<typeof nearest> = null;
      if (kept !== undefined && kept !== null && map.cells.charCodeAt(kept) === ZERO && known[kept] === 1) {
        found = nearest(map, pose, (i, g, f) => (i === kept ? score(i, g, f) : Infinity), costs, scratch);
        if (found) target = kept;
      }
      // a way across the next tile of a wall's line is dearer (farEndGrid)
      const grid = farEndGrid(map, ledger, lanes.axis);
      if (!found) found = nearest(map, pose, score, costs, scratch, grid);
      const rules = { lanes, end, penalties, costs, scratch };
      const endgame = zerosAtMost(map, known, ROLL_LEFT);
      const close = !endgame && zerosAtMost(map, known, CLOSE_LEFT) && blockedShare(map) <= CLOSE_BLOCKED;
      if (closeCalls && target === null && found && !mapKnown && close) {
        const call = closeCall(
          map,
          pose,
          found,
          score,
          { ...rules, rollout, grid },
          {
            budget: ROLL_BUDGET,
            tie: CLOSE_TIE,
            margin: CLOSE_MARGIN,
          },
        );
        found = call.path;
        target = call.target;
      }
      if (target === null && found && !mapKnown && endgame) {
        const margin = ledger.objects.some((o) => o.moving) ? ROLL_MARGIN_MOVING : ROLL_MARGIN;
        const relane = () => {
          const anew = planLanes(input.room, pose);
          return { lanes: anew, score: scoreWith(anew) };
        };
        const limits = { k: ROLL_K, budget: ROLL_BUDGET, margin };
        const chosen = endgameGoal(map, pose, found, score, rules, rollout, limits, relane);
        found = chosen.path;
        target = chosen.target;
        if (chosen.lanes) memory = { ...memory, lanes: chosen.lanes };
      }
      // going round without the map changing: the goal found now is driven to its end (STALL_PER_TILE)
      if (target === null && found && stall.decisions >= STALL_PER_TILE * map.size + STALL_SLACK) {
        const goal = found.poses[found.poses.length - 1];
        if (goal && map.get(goal) === "0") target = map.index(goal);
      }
      // part-way into the tile ahead, backing up before a turn is a move a plan that starts backward spares
      const path =
        found && (input.partway ?? 0) > 0 ? backwardFirst(map, pose, found, score, costs, scratch) : found;
      const last = path?.poses[path.poses.length - 1];
      if (path && last) {
        const decision: StrategyDecision = { kind: "goal", goal: { col: last.col, row: last.row }, path };
        return { map, memory: { ...memory, target }, decision: held(decision) ?? decision };
      }
      return out(nextDue === null ? { kind: "done" } : { kind: "wait", until: nextDue });
    },
    toEnd(input: StrategyInput): EndOutcome {
      const seen = rechecks.observe(input.map, input.memory.ledger, input.pose);
      const memory = { ...input.memory, ledger: seen.ledger };
      const out = routeToEnd(rechecks, { ...input, map: seen.map, memory }, (map, from, goal) =>
        plan(map, from, goal, costs, scratch),
      );
      return { ...out, memory };
    },
  };
}

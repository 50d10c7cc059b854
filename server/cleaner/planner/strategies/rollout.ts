import { FACINGS, type Cell, type Facing, type Pose } from "../../../../shared/tiles.js";
import { towards } from "../astar.js";
import type { MoveCosts, Path } from "../Path.js";
import { reachable } from "../reachable.js";
import type { SearchScratch } from "../SearchScratch.js";
import type { SearchGrid, StateSearch } from "../StateSearch.js";
import { TILE_CODE, type TileMap } from "../TileMap.js";
import type { GoalScore } from "../nearest.js";
import { FirstLane, GoalRanking, type GoalPenalties } from "./goalScore.js";
import type { LanePlan } from "./lanePlan.js";
import { alongEdge } from "./alongEdge.js";

const { free: ZERO, clean: CLEAN, obstacle: BLOCKED, suspect: SUSPECT, recheck: RECHECK } = TILE_CODE;
const DC = [0, 1, 0, -1] as const;
const DR = [-1, 0, 1, 0] as const;

/** What a rollout needs besides the map and the pose: the rules' lane plan, penalties and costs. */
export interface RolloutRules {
  readonly lanes: LanePlan;
  readonly end: Cell;
  readonly penalties: GoalPenalties;
  readonly costs: MoveCosts;
  readonly scratch: SearchScratch;
}

const passable = (code: number): boolean => code === ZERO || code === CLEAN;

/** A 32-bit integer hash (xorshift-multiply): the key of a tile's code, or of a pose, in a state's hash. */
function mix(x: number): number {
  let h = x ^ (x >>> 16);
  h = Math.imul(h, 0x7feb352d);
  h ^= h >>> 15;
  h = Math.imul(h, 0x846ca68b);
  return (h ^ (h >>> 16)) >>> 0;
}

/** Two independent keys of tile `i` holding `code` (XORed into a 64-bit hash of the believed map). */
const key1 = (i: number, code: number): number => mix(i * 256 + code);
const key2 = (i: number, code: number): number => mix(key1(i, code) ^ 0x9e3779b9);

/** States whose rest is known per lane plan at most; more, and the plan's entries start again. */
const REMEMBERED = 50_000;

/**
 * The moves the goal-by-goal rules would still need after a goal, if the map were true (every tile not met
 * yet free, every suspect an obstacle): straight on along the lane while the tile ahead is uncleaned (and
 * across the lanes along an edge, as the run does), else the goal goalScore ranks first (the rules' own
 * search, stopped at that goal's rank), driven to its end; then the way to the end-point. The believed map
 * is one typed array per instance, copied once per rollout and mutated in place (a tile cleaned per move),
 * so a rollout allocates nothing per step (but a remembered state's key); its
 * reach (the tiles the rules may pick) is flooded once, since cleaning a tile never changes it. The
 * searches' expanded states are counted against a budget, never the clock: the same map gives the same
 * moves on any machine.
 */
export class Rollout {
  private codes = new Uint8Array(0);
  private known = new Uint8Array(0);
  private zeros = new Int32Array(0);
  /** search states this rollout's budget has left (`budget` sets it) */
  private left = 0;
  private readonly grid: { cols: number; rows: number; codes: Uint8Array } = {
    cols: 0,
    rows: 0,
    codes: this.codes,
  };
  private readonly pose: { col: number; row: number; facing: Facing } = { col: 0, row: 0, facing: "n" };
  /** the believed map's hash (two halves, tile keys XORed), kept as the rollout cleans tiles */
  private hash1 = 0;
  private hash2 = 0;
  /**
   * per lane plan, the moves the rules need from a state (believed map and pose, by hash) of a rollout
   * played to its end: the rules are the same at every decision, so the next decision's rollout, which
   * mostly starts where this one's next step ended, costs no search states (and none of its budget)
   */
  private readonly rests = new WeakMap<LanePlan, Map<string, number>>();
  /** the states of the rollout being played (keys) and its moves on reaching each */
  private readonly passed: string[] = [];
  private readonly passedMoves: number[] = [];

  /** Search states the rollouts from now on may expand in all (a decision's share). */
  budget(states: number): void {
    this.left = states;
  }

  /** States the budget last set has left. */
  get remaining(): number {
    return this.left;
  }

  /**
   * The goal `score` ranks first on `map` (nearest's search), its states counted against the budget: null
   * when there is none, or when the budget runs out first (then `remaining` is 0 or less). `grid`: what the
   * search reads, `map` by default (nearest's grid: one with farEnd's extra costs)
   */
  nearest(
    map: TileMap,
    from: Pose,
    score: GoalScore,
    rules: RolloutRules,
    grid: SearchGrid = map,
  ): Path | null {
    return rules.scratch.withSearch(map.size, (search) => {
      const state = search.run(grid, from, score, null, rules.costs, this.left);
      this.left -= search.expanded;
      return state < 0 ? null : search.path(map, from, state);
    });
  }

  /**
   * `path`'s moves (a goal's path from the rules' search on `map` from `from`) plus the moves a rollout from
   * its end says are left; `limit` (or more) when that many are reached first (a rollout longer than the best
   * so far need not finish), null when the budget runs out first (the cost is not known). `remember`: look
   * the states the rollout passes up among those of the rollouts played to their end before, and keep its
   * own (a state met before costs no search states: its rest is known)
   */
  cost(
    map: TileMap,
    from: Pose,
    path: Path,
    rules: RolloutRules,
    limit: number,
    remember = false,
  ): number | null {
    this.load(map, path, remember);
    const last = path.poses[path.poses.length - 1] ?? from;
    Object.assign(this.pose, { col: last.col, row: last.row, facing: last.facing });
    const rests = remember ? this.restsOf(rules.lanes) : null;
    const rest = rules.scratch.withSearch(map.size, (search) =>
      this.play(search, rules, limit - path.moves.length, rests),
    );
    return rest === null ? null : path.moves.length + rest;
  }

  /** The rests known for the rules with `lanes` (started again when REMEMBERED are). */
  private restsOf(lanes: LanePlan): Map<string, number> {
    let rests = this.rests.get(lanes);
    if (!rests || rests.size >= REMEMBERED) {
      rests = new Map();
      this.rests.set(lanes, rests);
    }
    return rests;
  }

  /**
   * The believed map: `map` with `path` driven (0 and p on it cleaned), then every t and p an obstacle; its
   * hash too when `hashed`
   */
  private load(map: TileMap, path: Path, hashed: boolean): void {
    const { size, cols, rows } = map;
    if (this.codes.length < size) {
      this.codes = new Uint8Array(size);
      this.known = new Uint8Array(size);
      this.zeros = new Int32Array(size);
    }
    const { codes } = this;
    codes.set(map.codes);
    for (const p of path.poses) {
      const i = p.row * cols + p.col;
      if (codes[i] === ZERO || codes[i] === RECHECK) codes[i] = CLEAN;
    }
    for (let i = 0; i < size; i++) if (codes[i] === SUSPECT || codes[i] === RECHECK) codes[i] = BLOCKED;
    let h1 = 0;
    let h2 = 0;
    if (hashed)
      for (let i = 0; i < size; i++) {
        h1 ^= key1(i, codes[i] as number);
        h2 ^= key2(i, codes[i] as number);
      }
    this.hash1 = h1;
    this.hash2 = h2;
    Object.assign(this.grid, { cols, rows, codes });
  }

  /**
   * The rules played from `this.pose` on the believed map: the moves (`limit` or more once that many are
   * reached), or null (budget). `rests`: the states met before and their rest (null: none looked up or kept)
   */
  private play(
    search: StateSearch,
    rules: RolloutRules,
    limit: number,
    rests: Map<string, number> | null,
  ): number | null {
    const { grid, codes, known, zeros, pose, passed, passedMoves } = this;
    const { cols, rows } = grid;
    const { lanes, end, penalties, costs, scratch } = rules;
    passed.length = 0;
    passedMoves.length = 0;
    reachable(grid, pose, passable, scratch, known);
    let count = 0;
    for (let i = 0; i < cols * rows; i++) if (codes[i] === ZERO && known[i] === 1) zeros[count++] = i;
    const ranking = new GoalRanking(grid, known, lanes, end, penalties);
    // the robot of the first lane's reach is this.pose, moved in place
    const first = new FirstLane(cols, lanes.rank, penalties.laneReach, pose);
    const vertical = lanes.axis === "col";
    // every goal farther than `nearby` pays endBonus (GoalRanking; no suspect is a goal here: all are
    // obstacles), so a search may stop that much sooner, with the same goal: about half the states
    const { nearby, endBonus } = penalties;
    const least = (g: number): number => (g > nearby ? g + endBonus : g);
    let moves = 0;
    // a state met before (at the start, or after a goal's drive): its rest is known, no search needed
    let restKnown = -1;
    const lookUp = (): boolean => {
      if (!rests) return false;
      const state = this.stateKey();
      restKnown = rests.get(state) ?? -1;
      if (restKnown >= 0) return true;
      passed.push(state);
      passedMoves.push(moves);
      return false;
    };
    let hit = lookUp();
    while (!hit && moves < limit) {
      const f = FACINGS.indexOf(pose.facing);
      const col = pose.col + (DC[f] as number);
      const row = pose.row + (DR[f] as number);
      const ahead = row * cols + col;
      const inside = col >= 0 && row >= 0 && col < cols && row < rows;
      if (inside && (vertical === (f === 0 || f === 2) || alongEdge(grid, pose.col, pose.row, f)))
        if (codes[ahead] === ZERO) {
          this.clean(ahead);
          pose.col = col;
          pose.row = row;
          moves++;
          continue;
        }
      // the 0s left (those cleaned since dropped), and the first lane among them as goalScore counts it
      first.clear();
      let kept = 0;
      for (let k = 0; k < count; k++) {
        const i = zeros[k] as number;
        if (codes[i] !== ZERO) continue;
        zeros[kept++] = i;
        first.add(i);
      }
      count = kept;
      if (count === 0) break;
      ranking.firstLane = first.lane;
      const state = search.run(grid, pose, ranking.score, null, costs, this.left, least);
      this.left -= search.expanded;
      if (state < 0) {
        if (this.left <= 0) return null;
        break;
      }
      moves += this.drive(search, state);
      hit = lookUp();
    }
    let total: number;
    if (hit) total = moves + restKnown;
    else {
      if (moves >= limit) return limit;
      const endIndex = end.row * cols + end.col;
      const home = search.run(
        grid,
        pose,
        (tile, g) => (tile === endIndex ? g : Infinity),
        towards(cols, end, costs),
        costs,
        this.left,
      );
      this.left -= search.expanded;
      if (home < 0 && this.left <= 0) return null;
      total = moves + (home < 0 ? 0 : this.drive(search, home));
    }
    // a rollout played to its end (or to a state met before): the rest from every state it passed is known
    if (rests)
      for (let k = 0; k < passed.length; k++)
        rests.set(passed[k] as string, total - (passedMoves[k] as number));
    return total;
  }

  /** The believed map's and the pose's hash: the key of a rollout's state. */
  private stateKey(): string {
    const { pose, grid } = this;
    const at = (pose.row * grid.cols + pose.col) * 4 + FACINGS.indexOf(pose.facing);
    return `${(this.hash1 ^ mix(at + 0x51ed27)) >>> 0}:${(this.hash2 ^ mix(at ^ 0x2545f491)) >>> 0}`;
  }

  /** Cleans tile `i` of the believed map (a 0), its hash kept. */
  private clean(i: number): void {
    this.codes[i] = CLEAN;
    this.hash1 ^= key1(i, ZERO) ^ key1(i, CLEAN);
    this.hash2 ^= key2(i, ZERO) ^ key2(i, CLEAN);
  }

  /** Drives the path the search found to `state`: cleans its tiles, moves the pose there; its moves. */
  private drive(search: StateSearch, state: number): number {
    let moves = 0;
    for (let s = state; search.parentOf(s) >= 0; s = search.parentOf(s)) {
      const i = s >> 2;
      if (this.codes[i] === ZERO) this.clean(i);
      moves++;
    }
    const tile = state >> 2;
    this.pose.col = tile % this.grid.cols;
    this.pose.row = (tile / this.grid.cols) | 0;
    this.pose.facing = FACINGS[state & 3] as Facing;
    return moves;
  }
}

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

/**
 * The moves the goal-by-goal rules would still need after a goal, if the map were true (every tile not met
 * yet free, every suspect an obstacle): straight on along the lane while the tile ahead is uncleaned (and
 * across the lanes along an edge, as the run does), else the goal goalScore ranks first (the rules' own
 * search, stopped at that goal's rank), driven to its end; then the way to the end-point. The believed map is one typed array per instance, copied once per
 * rollout and mutated in place (a tile cleaned per move), so a rollout allocates nothing per step; its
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
   * its end says are left; `limit` when that many are reached first (a rollout longer than the best so far
   * need not finish), null when the budget runs out first (the cost is not known).
   */
  cost(map: TileMap, from: Pose, path: Path, rules: RolloutRules, limit: number): number | null {
    this.load(map, path);
    const last = path.poses[path.poses.length - 1] ?? from;
    Object.assign(this.pose, { col: last.col, row: last.row, facing: last.facing });
    const rest = rules.scratch.withSearch(map.size, (search) =>
      this.play(search, rules, limit - path.moves.length),
    );
    return rest === null ? null : path.moves.length + rest;
  }

  /** The believed map: `map` with `path` driven (0 and p on it cleaned), then every t and p an obstacle. */
  private load(map: TileMap, path: Path): void {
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
    Object.assign(this.grid, { cols, rows, codes });
  }

  /** The rules played from `this.pose` on the believed map: the moves, `limit` at most, or null (budget). */
  private play(search: StateSearch, rules: RolloutRules, limit: number): number | null {
    const { grid, codes, known, zeros, pose } = this;
    const { cols, rows } = grid;
    const { lanes, end, penalties, costs, scratch } = rules;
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
    while (moves < limit) {
      const f = FACINGS.indexOf(pose.facing);
      const col = pose.col + (DC[f] as number);
      const row = pose.row + (DR[f] as number);
      const ahead = row * cols + col;
      const inside = col >= 0 && row >= 0 && col < cols && row < rows;
      if (inside && (vertical === (f === 0 || f === 2) || alongEdge(grid, pose.col, pose.row, f)))
        if (codes[ahead] === ZERO) {
          codes[ahead] = CLEAN;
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
    }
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
    return moves + (home < 0 ? 0 : this.drive(search, home));
  }

  /** Drives the path the search found to `state`: cleans its tiles, moves the pose there; its moves. */
  private drive(search: StateSearch, state: number): number {
    let moves = 0;
    for (let s = state; search.parentOf(s) >= 0; s = search.parentOf(s)) {
      const i = s >> 2;
      if (this.codes[i] === ZERO) this.codes[i] = CLEAN;
      moves++;
    }
    const tile = state >> 2;
    this.pose.col = tile % this.grid.cols;
    this.pose.row = (tile / this.grid.cols) | 0;
    this.pose.facing = FACINGS[state & 3] as Facing;
    return moves;
  }
}

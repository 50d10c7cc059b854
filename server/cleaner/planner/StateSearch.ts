import { FACINGS, type Facing, type Pose } from "../../../shared/tiles.js";
import { BinaryHeap } from "./BinaryHeap.js";
import { BucketQueue } from "./BucketQueue.js";
import { posesAlong, type DriveMove, type MoveCosts, type Path } from "./Path.js";
import { TILE_CODE, isWalkableCode, type TileMap } from "./TileMap.js";

/**
 * What a search reads of a map: its size and a tile code (TILE_CODE) per tile, row by row. A TileMap is
 * one; an endgame rollout (strategies/rollout.ts) searches a believed map of its own, mutated in place.
 */
export interface SearchGrid {
  readonly cols: number;
  readonly rows: number;
  readonly codes: Uint8Array;
  /**
   * per tile, a whole extra cost of driving onto it (forward, or backward onto an unknown tile), at most
   * `extraMax`: a tile the strategy expects to bump (strategies/farEnd.ts); absent: none
   */
  readonly extra?: Uint8Array;
  readonly extraMax?: number;
}

/** Facing index i is FACINGS[i] (n e s w): turning right is +1, left is +3 (mod 4). */
const DC = [0, 1, 0, -1] as const;
const DR = [-1, 0, 1, 0] as const;
const { recheck: SUSPECT, clean: CLEAN, free: FREE } = TILE_CODE;
const VIA_FORWARD = 1;
const VIA_LEFT = 2;
const VIA_RIGHT = 3;
const VIA_BACKWARD = 4;
const VIA_MOVE: readonly DriveMove[] = ["w", "w", "a", "d", "s"];

export function facingIndex(f: Facing): number {
  return FACINGS.indexOf(f);
}

interface Queue {
  readonly size: number;
  clear(): void;
  push(value: number, key: number, tie: number): void;
  peekKey(): number;
  pop(): number;
}

/** Admissible estimate of the cost left from tile `cell` facing `facing` (0..3); null: none (Dijkstra). */
export type Estimate = ((cell: number, facing: number) => number) | null;

/**
 * Best-first search over robot states (tile, facing): state = tile * 4 + facing. All bookkeeping lives in
 * typed arrays owned by the search, never on the map (PathFinding.js's flaw), and is reused between
 * searches (a SearchScratch keeps the instance): a generation stamp marks which entries belong to the current search, so starting a search
 * costs nothing however big the room is.
 */
export class StateSearch {
  private g = new Float64Array(0);
  private parent = new Int32Array(0);
  private via = new Uint8Array(0);
  private seen = new Uint32Array(0);
  private closed = new Uint32Array(0);
  private gen = 0;
  /** states the last `run` expanded (a rollout's budget counts them: moves must not depend on the clock) */
  expanded = 0;
  private readonly heap = new BinaryHeap();
  private readonly buckets = new Map<number, BucketQueue>();

  /**
   * Search from `from` for the goal state with the lowest score. `score(tile, g, facing)` is Infinity when the tile
   * is no goal, else at least `g` (the path cost), so the search stops once no cheaper state is left:
   * `g` itself gives the nearest goal, `g` plus a penalty lets a strategy rank goals. Returns -1 when no
   * goal is reachable, or when `limit` states were expanded before the search could stop. `least(g)`, when
   * given (a search without `estimate`), is a score no goal reached at a cost of `g` or more can beat
   * (never below `g`, never smaller for a larger `g`): the search stops once it reaches the best score so far,
   * with the same goal and fewer states expanded (a rollout's budget goes further).
   */
  run(
    map: SearchGrid,
    from: Pose,
    score: (tile: number, g: number, facing: number) => number,
    estimate: Estimate,
    costs: MoveCosts,
    limit = Infinity,
    least?: (g: number) => number,
  ): number {
    const { cols, rows, codes, extra } = map;
    if (!(from.col >= 0 && from.row >= 0 && from.col < cols && from.row < rows))
      throw new RangeError(`tile (${from.col},${from.row}) is outside the ${cols}×${rows} map`);
    const gen = this.nextGen();
    const { g, parent, via, seen, closed } = this;
    const heap = this.queueFor(costs, estimate, extra ? (map.extraMax ?? 255) : 0);
    const start = (from.row * cols + from.col) * 4 + facingIndex(from.facing);
    heap.clear();
    seen[start] = gen;
    g[start] = 0;
    parent[start] = -1;
    heap.push(start, estimate ? estimate(start >> 2, start & 3) : 0, 0);
    const suspect = costs.suspect ?? 0;
    const backward = costs.backward ?? -1;
    const backwardUnknown = costs.backwardUnknown ?? -1;
    let best = -1;
    let bestScore = Infinity;
    let expanded = 0;
    const relax = (s: number, to: number, cost: number, how: number): void => {
      if (seen[to] === gen && cost >= (g[to] as number)) return;
      seen[to] = gen;
      g[to] = cost;
      parent[to] = s;
      via[to] = how;
      // ties on f go to the deeper state, which finds the goal with fewer expansions
      heap.push(to, cost + (estimate ? estimate(to >> 2, to & 3) : 0), -cost);
    };
    while (heap.size > 0 && (least && !estimate ? least(heap.peekKey()) : heap.peekKey()) < bestScore) {
      const s = heap.pop();
      if (closed[s] === gen) continue;
      if (expanded++ >= limit) {
        best = -1;
        break;
      }
      closed[s] = gen;
      const cell = s >> 2;
      const f = s & 3;
      const gs = g[s] as number;
      const sc = score(cell, gs, f);
      if (sc < bestScore) {
        bestScore = sc;
        best = s;
      }
      const col = (cell % cols) + (DC[f] as number);
      const row = ((cell / cols) | 0) + (DR[f] as number);
      if (col >= 0 && row >= 0 && col < cols && row < rows) {
        const ahead = row * cols + col;
        const code = codes[ahead] as number;
        if (isWalkableCode(code))
          relax(
            s,
            ahead * 4 + f,
            gs + costs.forward + (code === SUSPECT ? suspect : 0) + (extra ? (extra[ahead] as number) : 0),
            VIA_FORWARD,
          );
      }
      relax(s, cell * 4 + ((f + 3) & 3), gs + costs.turn, VIA_LEFT);
      relax(s, cell * 4 + ((f + 1) & 3), gs + costs.turn, VIA_RIGHT);
      if (backward > 0) {
        const bcol = (cell % cols) - (DC[f] as number);
        const brow = ((cell / cols) | 0) - (DR[f] as number);
        if (bcol >= 0 && brow >= 0 && bcol < cols && brow < rows) {
          const behind = brow * cols + bcol;
          const code = codes[behind] as number;
          if (code === CLEAN) relax(s, behind * 4 + f, gs + backward, VIA_BACKWARD);
          else if (code === FREE && backwardUnknown >= 0)
            relax(
              s,
              behind * 4 + f,
              gs + backward + backwardUnknown + (extra ? (extra[behind] as number) : 0),
              VIA_BACKWARD,
            );
        }
      }
    }
    this.expanded = expanded;
    return best;
  }

  /** The state `state` was reached from in the last `run` (-1 for its start): a path walked without a copy. */
  parentOf(state: number): number {
    return this.parent[state] as number;
  }

  /** The path from the search's start to `state`, one of the states `run` just returned. */
  path(map: TileMap, from: Pose, state: number): Path {
    const moves: DriveMove[] = [];
    for (let s = state; (this.parent[s] as number) >= 0; s = this.parent[s] as number)
      moves.push(VIA_MOVE[this.via[s] as number] as DriveMove);
    moves.reverse();
    return { moves, poses: posesAlong(from, moves), cost: this.g[state] as number };
  }

  /**
   * Dijkstra over integer costs (the strategies' many-goal searches, the usual case) gets a bucket queue: a
   * key grows by one move's cost at most. A* keeps the heap, whose ties prefer the deeper state.
   */
  private queueFor(costs: MoveCosts, estimate: Estimate, extraMax: number): Queue {
    const suspect = costs.suspect ?? 0;
    const backward = costs.backward ?? 0;
    const unknown = costs.backwardUnknown ?? 0;
    const integral = [costs.forward, costs.turn, suspect, backward, unknown].every(Number.isInteger);
    if (estimate || !integral) return this.heap;
    const span = Math.max(costs.forward + suspect + extraMax, costs.turn, backward + unknown + extraMax, 1);
    let queue = this.buckets.get(span);
    if (!queue) {
      queue = new BucketQueue(span);
      this.buckets.set(span, queue);
    }
    return queue;
  }

  /** Grows the arrays to `tiles` tiles (they are reused by later searches, see SearchScratch). */
  ensure(tiles: number): this {
    const n = tiles * 4;
    if (this.g.length < n) {
      this.g = new Float64Array(n);
      this.parent = new Int32Array(n);
      this.via = new Uint8Array(n);
      this.seen = new Uint32Array(n);
      this.closed = new Uint32Array(n);
      this.gen = 0;
    }
    return this;
  }

  private nextGen(): number {
    if (this.gen >= 0xffffffff) {
      this.seen.fill(0);
      this.closed.fill(0);
      this.gen = 0;
    }
    return ++this.gen;
  }
}

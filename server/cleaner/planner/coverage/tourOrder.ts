import type { Cell, Pose } from "../../../../shared/tiles.js";
import { FACINGS } from "../../../../shared/tiles.js";
import { flood, type CoverageGrid } from "./coverageGrid.js";
import { tileOf, type Segment } from "./segments.js";

/**
 * A segment swept one way: oriented id `2k + o` of segment k, o = 0 entered at `lo` (facing s or e), o = 1
 * at `hi` (n or w). `id ^ 1` is the same segment swept the other way.
 */
export interface Ends {
  /** per oriented id: the tile the sweep starts on, the tile it ends on, its heading (0..3, n e s w) */
  readonly entry: Int32Array;
  readonly exit: Int32Array;
  readonly heading: Int32Array;
}

export function endsOf(grid: CoverageGrid, segments: readonly Segment[]): Ends {
  const m = segments.length * 2;
  const entry = new Int32Array(m);
  const exit = new Int32Array(m);
  const heading = new Int32Array(m);
  segments.forEach((s, k) => {
    const lo = tileOf(grid, s, s.lo);
    const hi = tileOf(grid, s, s.hi);
    entry[2 * k] = lo;
    exit[2 * k] = hi;
    heading[2 * k] = s.vertical ? 2 : 1;
    entry[2 * k + 1] = hi;
    exit[2 * k + 1] = lo;
    heading[2 * k + 1] = s.vertical ? 0 : 3;
  });
  return { entry, exit, heading };
}

function turns(a: number, b: number): number {
  const d = (b - a + 4) & 3;
  return d === 0 ? 0 : d === 2 ? 2 : 1;
}

/**
 * The fewest turns of a drive on an empty grid from heading `ha` over the offset (dc, dr) to heading `hb`
 * (-1: any), in one or two straight legs, each driven forward or backward.
 */
export function legTurns(ha: number, dc: number, dr: number, hb: number): number {
  if (dc === 0 && dr === 0) return hb < 0 ? 0 : turns(ha, hb);
  const x = dc > 0 ? 1 : 3;
  const y = dr > 0 ? 2 : 0;
  // one leg (either heading on its axis) or two legs in either order; no closures: this is the inner loop
  if (dr === 0 || dc === 0) {
    const leg = dr === 0 ? x : y;
    const back = (leg + 2) & 3;
    const viaLeg = turns(ha, leg) + (hb < 0 ? 0 : turns(leg, hb));
    const viaBack = turns(ha, back) + (hb < 0 ? 0 : turns(back, hb));
    return viaLeg < viaBack ? viaLeg : viaBack;
  }
  let best = 4;
  for (let order = 0; order < 2; order++) {
    const first = order === 0 ? x : y;
    const second = order === 0 ? y : x;
    for (let a = 0; a < 2; a++)
      for (let b = 0; b < 2; b++) {
        const h1 = a === 0 ? first : (first + 2) & 3;
        const h2 = b === 0 ? second : (second + 2) & 3;
        const t = turns(ha, h1) + 1 + (hb < 0 ? 0 : turns(h2, hb));
        if (t < best) best = t;
      }
  }
  return best;
}

/** Above this many (endpoints × tiles) the estimate uses Manhattan distances instead of floods. */
const FLOOD_BUDGET = 8_000_000;

/**
 * The estimated moves between sweeps, as a matrix over oriented ids plus one more node (index m = 2 ×
 * segments): row m is the start pose, column m the end tile. cost(a, b) estimates the drive from where
 * sweep a ends (its exit tile and heading) to where sweep b starts (its entry tile, its heading): the tile
 * distance around obstacles, plus the turns of an L on an empty grid, plus two when obstacles force a
 * detour (a way round costs turns). Symmetric under reversal: cost(a, b) = cost(b ^ 1, a ^ 1), which 2-opt
 * relies on.
 */
export class TourCosts {
  readonly size: number;
  private readonly cost: Int32Array;

  /**
   * `floods`: the tile distances from each tile already flooded, shared by the decompositions one plan
   * tries (most sweep ends are the same tiles); null: Manhattan distances only.
   */
  constructor(
    grid: CoverageGrid,
    ends: Ends,
    start: Pose,
    end: Cell | null,
    floods: Map<number, Int32Array> | null = new Map(),
  ) {
    const m = ends.entry.length;
    this.size = m;
    const n = m + 1;
    const { cols } = grid;
    const startTile = start.row * cols + start.col;
    const startHeading = FACINGS.indexOf(start.facing);
    const endTile = end === null ? -1 : end.row * cols + end.col;
    const tiles = new Set<number>([startTile]);
    for (let a = 0; a < m; a++) tiles.add(ends.exit[a] as number);
    const dists = new Map<number, Int32Array>();
    if (floods && tiles.size * grid.free.length <= FLOOD_BUDGET) {
      const queue = new Int32Array(grid.free.length);
      for (const t of tiles) {
        let d = floods.get(t);
        if (d === undefined) {
          d = flood(grid.free, grid.cols, t, queue);
          floods.set(t, d);
        }
        dists.set(t, d);
      }
    }
    const cost = new Int32Array(n * n);
    for (let a = 0; a <= m; a++) {
      const from = a < m ? (ends.exit[a] as number) : startTile;
      const h = a < m ? (ends.heading[a] as number) : startHeading;
      const fc = from % cols;
      const fr = (from / cols) | 0;
      const row = dists.get(from);
      for (let b = 0; b <= m; b++) {
        const to = b < m ? (ends.entry[b] as number) : endTile;
        if (to < 0) continue;
        const dc = (to % cols) - fc;
        const dr = ((to / cols) | 0) - fr;
        const manhattan = Math.abs(dc) + Math.abs(dr);
        const d = row === undefined ? manhattan : (row[to] as number);
        // unreachable: a price no order wants, still finite so sums do not overflow; a detour costs turns
        const between = d < 0 ? 100_000 : d + (d > manhattan ? 2 : 0);
        cost[a * n + b] = between + legTurns(h, dc, dr, b < m ? (ends.heading[b] as number) : -1);
      }
    }
    this.cost = cost;
  }

  /** From the exit of `a` (m: the start) to the entry of `b` (m: the end tile). */
  at(a: number, b: number): number {
    return this.cost[a * (this.size + 1) + b] as number;
  }
}

/** The estimated moves of a whole order (oriented ids), start to end, transitions only. */
export function orderCost(costs: TourCosts, order: readonly number[]): number {
  const m = costs.size;
  let total = 0;
  let prev = m;
  for (const id of order) {
    total += costs.at(prev, id);
    prev = id;
  }
  return total + costs.at(prev, m);
}

/** Nearest neighbour: from the start, always the cheapest sweep next (either way round). */
export function greedyOrder(costs: TourCosts): number[] {
  const m = costs.size;
  const used = new Uint8Array(m >> 1);
  const order: number[] = [];
  let prev = m;
  for (let k = 0; k < m >> 1; k++) {
    let best = -1;
    let bestCost = Infinity;
    for (let id = 0; id < m; id++) {
      if (used[id >> 1] === 1) continue;
      const c = costs.at(prev, id);
      if (c < bestCost) {
        bestCost = c;
        best = id;
      }
    }
    used[best >> 1] = 1;
    order.push(best);
    prev = best;
  }
  return order;
}

/**
 * Local search on an order within `budget` evaluated moves (deterministic: a count, not a clock): 2-opt
 * (reverse a stretch of the order, each sweep in it turned the other way) and or-opt (move one to three
 * consecutive sweeps elsewhere, either way round, which includes turning one sweep round in place), first
 * improvement, until no move improves or the budget is spent. Returns the improved order.
 */
export function improveOrder(costs: TourCosts, start: readonly number[], budget: number): number[] {
  let order = [...start];
  const m = costs.size;
  const at = (a: number, b: number): number => costs.at(a, b);
  let left = budget;
  let improved = true;
  while (improved && left > 0) {
    improved = false;
    const len = order.length;
    // 2-opt
    for (let i = 0; i < len && left > 0; i++) {
      const prev = i === 0 ? m : (order[i - 1] as number);
      const first = order[i] as number;
      for (let j = i; j < len; j++) {
        left--;
        const last = order[j] as number;
        const next = j === len - 1 ? m : (order[j + 1] as number);
        const delta = at(prev, last ^ 1) + at(first ^ 1, next) - at(prev, first) - at(last, next);
        if (delta < 0) {
          const middle = order
            .slice(i, j + 1)
            .reverse()
            .map((id) => id ^ 1);
          order.splice(i, j - i + 1, ...middle);
          improved = true;
          break;
        }
      }
    }
    // or-opt: the block order[i..i+k-1] moved between order[p-1] and order[p]
    for (let k = 1; k <= 3 && left > 0; k++)
      for (let i = 0; i + k <= order.length && left > 0; i++) {
        const len2 = order.length;
        const prev = i === 0 ? m : (order[i - 1] as number);
        const next = i + k === len2 ? m : (order[i + k] as number);
        const head = order[i] as number;
        const tail = order[i + k - 1] as number;
        const removed = at(prev, head) + at(tail, next) - at(prev, next);
        let best = 0;
        let bestAt = -1;
        let bestFlip = false;
        for (let p = 0; p <= len2; p++) {
          if (p >= i && p <= i + k) continue;
          left--;
          const a = p === 0 ? m : (order[p - 1] as number);
          const b = p === len2 ? m : (order[p] as number);
          const kept = at(a, b);
          const straight = at(a, head) + at(tail, b) - kept - removed;
          const flipped = at(a, tail ^ 1) + at(head ^ 1, b) - kept - removed;
          if (straight < best) {
            best = straight;
            bestAt = p;
            bestFlip = false;
          }
          if (flipped < best) {
            best = flipped;
            bestAt = p;
            bestFlip = true;
          }
        }
        // a lone sweep turned round where it is
        if (k === 1) {
          const flip = at(prev, head ^ 1) + at(head ^ 1, next) - at(prev, head) - at(head, next);
          if (flip < best) bestAt = -2;
        }
        if (bestAt === -1) continue;
        improved = true;
        if (bestAt === -2) {
          order[i] = head ^ 1;
          continue;
        }
        const block = order.slice(i, i + k);
        const moved = bestFlip ? block.reverse().map((id) => id ^ 1) : block;
        const rest = [...order.slice(0, i), ...order.slice(i + k)];
        const p = bestAt > i ? bestAt - k : bestAt;
        order = [...rest.slice(0, p), ...moved, ...rest.slice(p)];
      }
  }
  return order;
}

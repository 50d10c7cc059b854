import type { Cell, Pose } from "../../../../shared/tiles.js";
import { FACINGS } from "../../../../shared/tiles.js";
import type { CoverageGrid } from "./coverageGrid.js";
import type { FloodCache } from "./FloodCache.js";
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

/** How far the exact distances reach from a sweep end, in tiles; beyond, the estimate is Manhattan-based. */
export const FLOOD_RADIUS = 14;
/** How many cheapest successors each sweep keeps for the order search (its neighbour list). */
const NEIGHBOURS = 8;
/** Above this many matrix entries ((ids + 1)², two bytes each) costs are computed on every call, not kept. */
const MATRIX_MAX = 4_000_000;
/** The price of a transition between tiles that do not reach each other: no order wants it, sums stay finite. */
const UNREACHABLE = 30_000;

/**
 * The estimated moves between sweeps over oriented ids plus one more node (index m = 2 × segments): as a
 * source the start pose, as a target the end tile. cost(a, b) estimates the drive from where sweep a ends
 * (its exit tile and heading) to where sweep b starts (its entry tile, its heading): the tile distance
 * around obstacles (exact within `FLOOD_RADIUS` of the exit, else at least the radius and the Manhattan
 * distance), plus the turns of an L on an empty grid, plus two when obstacles force a detour (a way round
 * costs turns). Symmetric under reversal: cost(a, b) = cost(b ^ 1, a ^ 1), which 2-opt relies on.
 * Each id keeps its `NEIGHBOURS` cheapest successors (`neighbours`), read off its exit's flood, nearest
 * first: the order search tries those, so a plan costs about ids × neighbours evaluations per pass, not ids².
 */
export class TourCosts {
  readonly size: number;
  /** per source id (and m, the start): its cheapest successors, `first[a]` to `first[a + 1]` in `list` */
  readonly first: Int32Array;
  readonly list: Int32Array;
  private readonly cost: Int16Array | null;
  private readonly n: number;
  private readonly cols: number;
  private readonly srcTile: Int32Array;
  private readonly srcHeading: Int32Array;
  private readonly srcComplete: Uint8Array;
  private readonly dstTile: Int32Array;
  private readonly dstHeading: Int32Array;
  private readonly radius: number;

  /** `floods`: the plan's flood cache (shared by the decompositions it tries); null: Manhattan only. */
  constructor(
    grid: CoverageGrid,
    ends: Ends,
    start: Pose,
    end: Cell | null,
    floods: FloodCache | null = null,
  ) {
    const m = ends.entry.length;
    this.size = m;
    const n = m + 1;
    this.n = n;
    const { cols } = grid;
    this.cols = cols;
    this.radius = floods ? floods.radius : 0;
    this.srcTile = new Int32Array(n);
    this.srcHeading = new Int32Array(n);
    this.dstTile = new Int32Array(n);
    this.dstHeading = new Int32Array(n);
    this.srcComplete = new Uint8Array(n);
    this.srcTile.set(ends.exit);
    this.srcHeading.set(ends.heading);
    this.dstTile.set(ends.entry);
    this.dstHeading.set(ends.heading);
    this.srcTile[m] = start.row * cols + start.col;
    this.srcHeading[m] = FACINGS.indexOf(start.facing);
    this.dstTile[m] = end === null ? -1 : end.row * cols + end.col;
    this.dstHeading[m] = -1;
    this.cost = n * n <= MATRIX_MAX ? new Int16Array(n * n).fill(-1) : null;
    // the ids entered at each tile (a linked list through `next`), the end node among them
    const byTile = new Int32Array(grid.free.length).fill(-1);
    const next = new Int32Array(n).fill(-1);
    for (let b = n - 1; b >= 0; b--) {
      const t = this.dstTile[b] as number;
      if (t < 0) continue;
      next[b] = byTile[t] as number;
      byTile[t] = b;
    }
    this.first = new Int32Array(n + 1);
    const list: number[] = [];
    const candId: number[] = [];
    const candCost: number[] = [];
    for (let a = 0; a <= m; a++) {
      this.first[a] = list.length;
      candId.length = 0;
      candCost.length = 0;
      if (floods) {
        const f = floods.get(this.srcTile[a] as number);
        // without a matrix a pair the flood reached is not told apart: no pair is called unreachable
        this.srcComplete[a] = f.complete && this.cost !== null ? 1 : 0;
        for (let k = 0; k < f.tiles.length; k++) {
          for (let b = byTile[f.tiles[k] as number] as number; b >= 0; b = next[b] as number) {
            const c = this.price(a, b, f.dist[k] as number);
            if (this.cost) this.cost[a * n + b] = c;
            if (b < m && (a === m || b >> 1 !== a >> 1)) {
              candId.push(b);
              candCost.push(c);
            }
          }
        }
      } else
        for (let b = 0; b < m; b++) {
          if (a < m && b >> 1 === a >> 1) continue;
          candId.push(b);
          candCost.push(this.price(a, b, -1));
        }
      // the cheapest successors: a selection over the flood's finds (nearest first, so ties keep distance)
      const take = Math.min(NEIGHBOURS, candId.length);
      for (let k = 0; k < take; k++) {
        let best = k;
        for (let j = k + 1; j < candId.length; j++)
          if ((candCost[j] as number) < (candCost[best] as number)) best = j;
        const id = candId[best] as number;
        const c = candCost[best] as number;
        candId[best] = candId[k] as number;
        candCost[best] = candCost[k] as number;
        candId[k] = id;
        candCost[k] = c;
        list.push(id);
      }
    }
    this.first[n] = list.length;
    this.list = Int32Array.from(list);
  }

  /** The estimate from source a to target b whose tile distance is `d` (-1: not known from a flood). */
  private price(a: number, b: number, d: number): number {
    const from = this.srcTile[a] as number;
    const to = this.dstTile[b] as number;
    const cols = this.cols;
    const dc = (to % cols) - (from % cols);
    const dr = ((to / cols) | 0) - ((from / cols) | 0);
    const manhattan = (dc < 0 ? -dc : dc) + (dr < 0 ? -dr : dr);
    let dist = d;
    if (dist < 0) {
      if (this.radius === 0) dist = manhattan;
      else if (this.srcComplete[a] === 1) return UNREACHABLE;
      // beyond the flood: further than its radius, and at least Manhattan
      else dist = manhattan > this.radius ? manhattan : this.radius + 1;
    }
    const between = dist + (dist > manhattan ? 2 : 0);
    return between + legTurns(this.srcHeading[a] as number, dc, dr, this.dstHeading[b] as number);
  }

  /** From the exit of `a` (m: the start) to the entry of `b` (m: the end tile). */
  at(a: number, b: number): number {
    if (b === this.size && (this.dstTile[b] as number) < 0) return 0;
    const cost = this.cost;
    if (cost === null) return this.price(a, b, -1);
    const k = a * this.n + b;
    const c = cost[k] as number;
    if (c >= 0) return c;
    const v = this.price(a, b, -1);
    cost[k] = v;
    return v;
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

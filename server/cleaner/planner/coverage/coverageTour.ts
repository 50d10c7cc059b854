import { FACINGS, type Cell, type Pose } from "../../../../shared/tiles.js";
import type { DriveMove } from "../Path.js";
import type { TileMap } from "../TileMap.js";
import { coverageGrid, type CoverageGrid } from "./coverageGrid.js";
import {
  DECOMPOSITIONS,
  orientation,
  SMALL_DECOMPOSITIONS,
  SMALL_ROOM,
  segmentsOf,
  tileOf,
  type Decomposition,
  type Segment,
} from "./segments.js";
import { DriveScratch } from "./DriveScratch.js";
import { fewestSegments } from "./fewestSegments.js";
import { FloodCache } from "./FloodCache.js";
import { endsOf, FLOOD_RADIUS, legTurns, orderCost, TourCosts } from "./tourCosts.js";
import { greedyOrder, improveOrder } from "./tourOrder.js";

const DC = [0, 1, 0, -1] as const;
const DR = [-1, 0, 1, 0] as const;
const MOVE: readonly DriveMove[] = ["w", "s", "a", "d"];

/** One sweep of the tour: a segment, the way it is swept, and the move index after which it is swept. */
export interface Sweep {
  readonly segment: Segment;
  /** swept from `hi` to `lo` (facing n or w) */
  readonly reverse: boolean;
  readonly doneAt: number;
}

/** A whole route over the known map: every move from `start` to the end tile, and the sweeps it is made of. */
export interface CoverageTour {
  readonly start: Pose;
  readonly moves: readonly DriveMove[];
  /** the pose after each move */
  readonly poses: readonly Pose[];
  readonly sweeps: readonly Sweep[];
  /** sweeps in order still to be driven after `moves` (a repaired tour drives only the next few) */
  readonly queued: readonly Queued[];
  readonly decomposition: Decomposition;
  /** the drive searches' memory, handed on to the repairs of this tour */
  readonly scratch: DriveScratch;
}

/** A sweep planned but not driven yet: a segment and the way round. */
export interface Queued {
  readonly segment: Segment;
  readonly reverse: boolean;
}

/** How many sweeps a repair drives at once; the rest stays queued in order, driven when reached. */
const REPAIR_AHEAD = 4;

export interface TourOptions {
  /** local-search moves evaluated per decomposition tried (a count, so plans are deterministic) */
  budget?: number;
  /** backward moves onto tiles not cleaned yet (a known map: true; a map still being learnt: false) */
  backwardOntoUncleaned?: boolean;
  /**
   * On a map still being learnt: when the tour cannot be followed, plan it anew instead of repairing it (a
   * repair keeps sweeps cut on guesses: on a first run it made routes far longer, median ×2.0 of the bound)
   */
  replan?: boolean;
}

/** The unit-cost search over (tile, heading) that drives the tour from sweep to sweep; owns its arrays. */
class Driver {
  /** the state (tile × 4 + heading) after each move, and the move (index into MOVE) */
  readonly states: number[] = [];
  readonly how: number[] = [];
  private readonly clean: Uint8Array;
  state: number;

  constructor(
    private readonly grid: CoverageGrid,
    start: Pose,
    private readonly backwardOntoUncleaned: boolean,
    private readonly scratch: DriveScratch,
  ) {
    this.clean = grid.clean.slice();
    this.state = (start.row * grid.cols + start.col) * 4 + FACINGS.indexOf(start.facing);
    this.clean[this.state >> 2] = 1;
  }

  isClean(tile: number): boolean {
    return this.clean[tile] === 1;
  }

  /** Drive the fewest moves to `tile` facing `heading` (-1: any). False when it cannot be reached. */
  driveTo(tile: number, heading: number): boolean {
    const start = this.state;
    if (start >> 2 === tile && (heading < 0 || (start & 3) === heading)) return true;
    const { cols, rows, free } = this.grid;
    const gen = ++this.scratch.gen;
    const { seen, parent, via, queue } = this.scratch;
    const clean = this.clean;
    const anyWay = this.backwardOntoUncleaned;
    let head = 0;
    let tail = 0;
    seen[start] = gen;
    parent[start] = -1;
    queue[tail++] = start;
    let found = -1;
    // breadth first over the four moves; no closures (this is the drive of every sweep of every plan)
    while (head < tail && found < 0) {
      const s = queue[head++] as number;
      const cell = s >> 2;
      const f = s & 3;
      const col = cell % cols;
      const row = (cell / cols) | 0;
      for (let k = 0; k < 4 && found < 0; k++) {
        let to: number;
        if (k === 0 || k === 1) {
          const sign = k === 0 ? 1 : -1;
          const c = col + sign * (DC[f] as number);
          const r = row + sign * (DR[f] as number);
          if (c < 0 || r < 0 || c >= cols || r >= rows) continue;
          const t = r * cols + c;
          if (free[t] !== 1 || (k === 1 && !anyWay && clean[t] !== 1)) continue;
          to = t * 4 + f;
        } else to = cell * 4 + (k === 2 ? (f + 3) & 3 : (f + 1) & 3);
        if (seen[to] === gen) continue;
        seen[to] = gen;
        parent[to] = s;
        via[to] = k;
        queue[tail++] = to;
        if (to >> 2 === tile && (heading < 0 || (to & 3) === heading)) found = to;
      }
    }
    if (found < 0) return false;
    const path = this.scratch.path;
    let len = 0;
    for (let s = found; s !== start; s = parent[s] as number) path[len++] = s;
    for (let k = len - 1; k >= 0; k--) this.record(path[k] as number, via[path[k] as number] as number);
    return true;
  }

  /** One move forward along the heading (the next tile of a sweep, free by construction). */
  forward(): void {
    const f = this.state & 3;
    const cell = this.state >> 2;
    const next = cell + (DR[f] as number) * this.grid.cols + (DC[f] as number);
    this.record(next * 4 + f, 0);
  }

  private record(s: number, move: number): void {
    this.state = s;
    this.clean[s >> 2] = 1;
    this.states.push(s);
    this.how.push(move);
  }

  /** The moves and poses driven so far. */
  route(): { moves: DriveMove[]; poses: Pose[] } {
    const cols = this.grid.cols;
    const moves: DriveMove[] = [];
    const poses: Pose[] = [];
    for (let k = 0; k < this.states.length; k++) {
      const s = this.states[k] as number;
      const cell = s >> 2;
      poses.push({ col: cell % cols, row: (cell / cols) | 0, facing: FACINGS[s & 3] as Pose["facing"] });
      moves.push(MOVE[this.how[k] as number] as DriveMove);
    }
    return { moves, poses };
  }
}

/**
 * The moves of sweeping `order` (oriented ids into `segments`) from `start`, then to `end`: each sweep is
 * cut down to the tiles still uncleaned at its ends (a drive between sweeps may have cleaned some) and left
 * out when none is; the drives between are the fewest moves on the known map.
 */
function drive(
  grid: CoverageGrid,
  order: readonly Queued[],
  start: Pose,
  end: Cell | null,
  backwardOntoUncleaned: boolean,
  scratch: DriveScratch,
  limit = Infinity,
): { driver: Driver; sweeps: Sweep[]; queued: Queued[] } {
  const driver = new Driver(grid, start, backwardOntoUncleaned, scratch);
  const sweeps: Sweep[] = [];
  let k = 0;
  for (; k < order.length && sweeps.length < limit; k++) {
    const { segment, reverse } = order[k] as Queued;
    const step = reverse ? -1 : 1;
    let from = reverse ? segment.hi : segment.lo;
    let to = reverse ? segment.lo : segment.hi;
    while (from !== to && driver.isClean(tileOf(grid, segment, from))) from += step;
    while (to !== from && driver.isClean(tileOf(grid, segment, to))) to -= step;
    if (from === to && driver.isClean(tileOf(grid, segment, from))) continue;
    const heading = segment.vertical ? (reverse ? 0 : 2) : reverse ? 3 : 1;
    // a single tile is entered any way round
    if (!driver.driveTo(tileOf(grid, segment, from), from === to ? -1 : heading)) continue;
    for (let a = from; a !== to; a += step) driver.forward();
    sweeps.push({ segment, reverse, doneAt: driver.states.length });
  }
  const queued = order.slice(k);
  if (queued.length === 0 && end !== null && grid.free[end.row * grid.cols + end.col] === 1)
    driver.driveTo(end.row * grid.cols + end.col, -1);
  return { driver, sweeps, queued };
}

/** The driven route as a tour. */
function tourOf(
  driven: { driver: Driver; sweeps: Sweep[]; queued: Queued[] },
  start: Pose,
  decomposition: Decomposition,
  scratch: DriveScratch,
): CoverageTour {
  const { moves, poses } = driven.driver.route();
  return { start, moves, poses, sweeps: driven.sweeps, queued: driven.queued, decomposition, scratch };
}

/** Local-search moves evaluated per decomposition (a count: the same plan on every machine). */
const DEFAULT_BUDGET = 50_000;
/** Orders estimated within this factor of the cheapest are driven to see which really is (small rooms: all). */
const DRIVE_WITHIN = 1.03;

/** Above this many tiles no tour is planned (the estimate matrix grows with the square of the sweeps). */
export const TOUR_MAX_TILES = 10_000;

/**
 * A whole coverage route over what `map` knows (0 and 1 free, t, p and x not), from `start` to `end`:
 * for each decomposition (lanes along columns, rows, or per region), the sweeps ordered by nearest
 * neighbour, improved by 2-opt and or-opt on estimated moves, then driven on the map; the tour with the
 * fewest moves wins. Null when nothing is left to clean or the room is too big to plan whole.
 */
export function planTour(
  map: TileMap,
  start: Pose,
  end: Cell,
  options: TourOptions = {},
): CoverageTour | null {
  const grid = gridToCover(map, start);
  if (grid === null) return null;
  const budget = options.budget ?? DEFAULT_BUDGET;
  const back = options.backwardOntoUncleaned ?? true;
  const floods = new FloodCache(grid, FLOOD_RADIUS);
  const cut = fewestSegments(grid);
  const scratch = new DriveScratch(grid.free.length * 4);
  const planned: Array<{ kind: Decomposition; sweeps: Queued[]; estimate: number }> = [];
  for (const kind of grid.tiles <= SMALL_ROOM ? SMALL_DECOMPOSITIONS : DECOMPOSITIONS) {
    const segments = segmentsOf(grid, orientation(grid, kind, cut));
    const costs = new TourCosts(grid, endsOf(grid, segments), start, end, floods);
    const order = improveOrder(costs, greedyOrder(costs), budget);
    let estimate = orderCost(costs, order);
    for (const s of segments) estimate += s.hi - s.lo;
    const sweeps = order.map((id) => ({ segment: segments[id >> 1] as Segment, reverse: (id & 1) === 1 }));
    planned.push({ kind, sweeps, estimate });
  }
  // only the orders estimated near the best are driven in a large room (driving is the dearest step after
  // the search); in a small one every order is
  let cheapest = Infinity;
  for (const p of planned) cheapest = Math.min(cheapest, p.estimate);
  let best: ReturnType<typeof drive> | null = null;
  let bestKind: Decomposition = "col";
  for (const p of planned) {
    if (grid.tiles > SMALL_ROOM && p.estimate > cheapest * DRIVE_WITHIN) continue;
    const driven = drive(grid, p.sweeps, start, end, back, scratch);
    if (best === null || driven.driver.states.length < best.driver.states.length) {
      best = driven;
      bestKind = p.kind;
    }
  }
  return best === null ? null : tourOf(best, start, bestKind, scratch);
}

/** What is left to clean from `pose`, or null when nothing is or the room is too big to plan whole. */
function gridToCover(map: TileMap, pose: Pose): CoverageGrid | null {
  if (map.size > TOUR_MAX_TILES) return null;
  const grid = coverageGrid(map, pose);
  return grid.tiles === 0 ? null : grid;
}

/**
 * The tour mended after the map changed at move `at` (the robot at `pose`, an obstacle learnt, or the end
 * of what was driven so far): the sweeps not yet done keep their order and direction, cut where the map now
 * blocks them; tiles no sweep covers any more get sweeps of their own, each put where it adds the fewest
 * estimated moves. Only the next few sweeps are driven (the rest stays queued, driven when the robot gets
 * there), so a repair costs a few short searches, not a new plan. Null when nothing is left to clean.
 */
export function repairTour(
  tour: CoverageTour,
  at: number,
  map: TileMap,
  pose: Pose,
  end: Cell,
  options: TourOptions = {},
): CoverageTour | null {
  const grid = gridToCover(map, pose);
  if (grid === null) return null;
  const { cols } = grid;
  const n = cols * grid.rows;
  // tiles no pending sweep covers take a plain orientation (a new minimum cut is a plan's cost, not a repair's)
  const fallback = orientation(
    grid,
    tour.decomposition === "cut-row" ? "row" : tour.decomposition === "cut-col" ? "col" : tour.decomposition,
  );
  const vertical = fallback.slice();
  const rank = new Int32Array(n).fill(-1);
  const reversed = new Uint8Array(n);
  const pending: Queued[] = [...tour.sweeps.filter((s) => s.doneAt > at), ...tour.queued];
  pending.forEach((s, k) => {
    for (let a = s.segment.lo; a <= s.segment.hi; a++) {
      const i = tileOf(grid, s.segment, a);
      if ((rank[i] as number) >= 0) continue;
      rank[i] = k;
      vertical[i] = s.segment.vertical ? 1 : 0;
      reversed[i] = s.reverse ? 1 : 0;
    }
  });
  const keyed: Array<{ key: number; q: Queued }> = [];
  const fresh: Queued[] = [];
  for (const segment of segmentsOf(grid, vertical)) {
    let key = Infinity;
    for (let a = segment.lo; a <= segment.hi; a++) {
      const r = rank[tileOf(grid, segment, a)] as number;
      if (r >= 0 && r < key) key = r;
    }
    const q = { segment, reverse: reversed[tileOf(grid, segment, segment.lo)] === 1 };
    if (key === Infinity) fresh.push(q);
    else keyed.push({ key, q });
  }
  keyed.sort((a, b) => a.key - b.key);
  const order = keyed.map((x) => x.q);
  insertAll(grid, order, fresh, pose);
  const scratch =
    tour.scratch.states === grid.free.length * 4 ? tour.scratch : new DriveScratch(grid.free.length * 4);
  const driven = drive(grid, order, pose, end, options.backwardOntoUncleaned ?? true, scratch, REPAIR_AHEAD);
  return tourOf(driven, pose, tour.decomposition, scratch);
}

/** Manhattan distance plus the turns of an L between two poses (tiles, headings; -1: any heading). */
function estimate(cols: number, from: number, h: number, to: number, hb: number): number {
  const dc = (to % cols) - (from % cols);
  const dr = ((to / cols) | 0) - ((from / cols) | 0);
  return (dc < 0 ? -dc : dc) + (dr < 0 ? -dr : dr) + legTurns(h, dc, dr, hb);
}

/**
 * Sweeps no pending sweep covers, each put (either way round) where it adds the fewest estimated moves
 * (Manhattan and turns) to `order`. The ends of the order are kept in flat arrays (entry, exit, heading per
 * place), so each insertion is one scan, with no allocation per place tried.
 */
function insertAll(grid: CoverageGrid, order: Queued[], fresh: readonly Queued[], pose: Pose): void {
  if (fresh.length === 0) return;
  const { cols } = grid;
  const entry: number[] = [];
  const exit: number[] = [];
  const heading: number[] = [];
  const endsOf = (q: Queued, reverse: boolean, out: number[]): void => {
    const lo = tileOf(grid, q.segment, q.segment.lo);
    const hi = tileOf(grid, q.segment, q.segment.hi);
    out[0] = reverse ? hi : lo;
    out[1] = reverse ? lo : hi;
    out[2] = q.segment.vertical ? (reverse ? 0 : 2) : reverse ? 3 : 1;
  };
  const e = [0, 0, 0];
  for (const q of order) {
    endsOf(q, q.reverse, e);
    entry.push(e[0] as number);
    exit.push(e[1] as number);
    heading.push(e[2] as number);
  }
  const startTile = pose.row * cols + pose.col;
  const startHeading = FACINGS.indexOf(pose.facing);
  const way = [
    [0, 0, 0],
    [0, 0, 0],
  ];
  for (const q of fresh) {
    endsOf(q, false, way[0] as number[]);
    endsOf(q, true, way[1] as number[]);
    let bestCost = Infinity;
    let bestAt = order.length;
    let bestWay = 0;
    for (let p = 0; p <= order.length; p++) {
      const from = p === 0 ? startTile : (exit[p - 1] as number);
      const h = p === 0 ? startHeading : (heading[p - 1] as number);
      const last = p === order.length;
      const kept = last ? 0 : estimate(cols, from, h, entry[p] as number, heading[p] as number);
      for (let w = 0; w < 2; w++) {
        const [en, ex, hd] = way[w] as [number, number, number];
        const added =
          estimate(cols, from, h, en, hd) +
          (last ? 0 : estimate(cols, ex, hd, entry[p] as number, heading[p] as number)) -
          kept;
        if (added < bestCost) {
          bestCost = added;
          bestAt = p;
          bestWay = w;
        }
      }
    }
    const [en, ex, hd] = way[bestWay] as [number, number, number];
    order.splice(bestAt, 0, { segment: q.segment, reverse: bestWay === 1 });
    entry.splice(bestAt, 0, en);
    exit.splice(bestAt, 0, ex);
    heading.splice(bestAt, 0, hd);
  }
}

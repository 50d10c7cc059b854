import { FACING_DELTA, type Cell, type Pose } from "../../../shared/tiles.js";
import { laneMatching } from "./laneMatching.js";

/** A room as the bound sees it: the tiles to clean, where the robot starts and where it must end. */
export interface CoverageRoom {
  /** one string per row, "1" on every tile to clean (reachable from the start), any other character elsewhere */
  readonly tiles: readonly string[];
  /** the robot's pose when the run starts; its tile is one of `tiles` */
  readonly start: Pose;
  /** where the run must end; no constraint when it is not one of `tiles` (the end-point is cut off) */
  readonly end: Cell;
}

/** The bound and the parts it is the sum of (docs/performance.md proves each). */
export interface LowerBound {
  /** moves no route can beat: forward + backward + 90° turns */
  readonly moves: number;
  /** forward and backward moves: tiles − 1 + deadEnds, raised by the colour count of the checkerboard */
  readonly translations: number;
  /** tiles a route must enter again to come back out of dead-end corridors */
  readonly deadEnds: number;
  /** 90° turns: max(matching − 1, 2 × (biclique − 1)), plus one when the start's own lane is its tile */
  readonly turns: number;
  readonly tiles: number;
  /** a maximum matching of the row-lane / column-lane graph: the fewest lanes covering every tile (König) */
  readonly matching: number;
  /** k rows and k columns of tiles that all cross on tiles to clean: a cover takes all k of one side */
  readonly biclique: number;
  /** 1 when the start's facing cannot move the robot at all (both neighbours along it not to clean) */
  readonly startTurn: number;
}

/** A room's tiles as a grid: `free` is 1 on each tile to clean (`r * cols + c`), `at` says whether (c, r) is one. */
export interface TileGrid {
  readonly cols: number;
  readonly rows: number;
  readonly free: Uint8Array;
  readonly at: (c: number, r: number) => boolean;
}

/** The grid of `tiles` (one string per row, "1" on each tile to clean; rows may differ in length). */
export function tileGrid(tiles: readonly string[]): TileGrid {
  const rows = tiles.length;
  const cols = Math.max(0, ...tiles.map((r) => r.length));
  const free = new Uint8Array(cols * rows);
  tiles.forEach((line, r) => {
    for (let c = 0; c < line.length; c++) if (line[c] === "1") free[r * cols + c] = 1;
  });
  const at = (c: number, r: number): boolean =>
    c >= 0 && r >= 0 && c < cols && r < rows && free[r * cols + c] === 1;
  return { cols, rows, free, at };
}

/** Whether the start's facing cannot move the robot: neither neighbour along it is a tile to clean. */
export function stuckAtStart(grid: TileGrid, start: Pose): boolean {
  const { dc, dr } = FACING_DELTA[start.facing];
  return !grid.at(start.col + dc, start.row + dr) && !grid.at(start.col - dc, start.row - dr);
}

/** How big a room may be for the biclique search (it is O(cols² · rows² · cols) before pruning). */
const BICLIQUE_MAX_TILES = 4000;

/**
 * A lower bound on the moves of any route that enters every tile of `room.tiles` from `room.start` and
 * ends on `room.end` (when that is a tile to clean), counting moves as `npm run simulate` does. A route
 * that bumps or waits only adds moves, so the bound holds for real runs too. Pure, O(tiles × lanes) plus
 * the biclique search. The proof is docs/performance.md, "The lower bound".
 */
export function lowerBound(room: CoverageRoom): LowerBound {
  const grid = tileGrid(room.tiles);
  const { cols, rows, free, at } = grid;
  let tiles = 0;
  let black = 0;
  for (let i = 0; i < free.length; i++)
    if (free[i] === 1) {
      tiles++;
      if (((i % cols) + Math.floor(i / cols)) % 2 === 0) black++;
    }
  const { start, end } = room;
  if (!at(start.col, start.row))
    throw new RangeError(`the start (${start.col},${start.row}) is not one of the tiles to clean`);
  const endTile = at(end.col, end.row) ? end : null;
  const backtrack = deadEndReturns(free, cols, rows, start, endTile);
  const translations = translationsNeeded(tiles, black, start, endTile, backtrack);
  const matching = tiles > 1 ? laneMatching(free, cols, rows) : 0;
  const biclique = tiles > 1 ? largestBiclique(free, cols, rows) : 0;
  const startTurn = tiles > 1 && stuckAtStart(grid, start) ? 1 : 0;
  const turns = tiles > 1 ? Math.max(matching - 1, 2 * (biclique - 1)) + startTurn : 0;
  return {
    moves: translations + turns,
    translations,
    deadEnds: backtrack,
    turns,
    tiles,
    matching,
    biclique,
    startTurn,
  };
}

/**
 * Every tile but the start must be entered, one translation each: ≥ tiles − 1. A translation changes the
 * checkerboard colour, so the T + 1 tiles a route stands on alternate colours starting with the start's:
 * ⌈(T+1)/2⌉ of its colour and ⌊(T+1)/2⌋ of the other, each at least that colour's count; and when the route
 * must end on `end`, T is even exactly when start and end have the same colour. The least such T.
 */
function translationsNeeded(
  tiles: number,
  black: number,
  start: Cell,
  end: Cell | null,
  deadEnds: number,
): number {
  const startBlack = (start.col + start.row) % 2 === 0;
  const own = startBlack ? black : tiles - black;
  const other = tiles - own;
  for (let t = Math.max(0, tiles - 1 + deadEnds); ; t++) {
    if (Math.ceil((t + 1) / 2) < own || Math.floor((t + 1) / 2) < other) continue;
    if (end !== null && (t % 2 === 0) !== ((start.col + start.row) % 2 === (end.col + end.row) % 2)) continue;
    return t;
  }
}

/**
 * Re-entries forced by dead-end corridors. A corridor p1..pm (pm has one neighbour, p1..pm−1 two, p1 next
 * to a junction j of three or more): a route that starts and ends outside it walks in to pm and back out
 * to j, entering pm−1..p1 and j again, m re-entries; with the start on pk (k from the junction), it
 * re-enters at least min(m − k, k) tiles (to pm and back past pk, or out to j first and back in to pk);
 * the same with the end (a route read backwards). Re-entries of different corridors are different moves.
 * With no end tile the route may stop inside one corridor: the largest corridor's share is left out. A
 * room that is one corridor is counted exactly: out to the nearer end, along, and back to the end tile.
 */
function deadEndReturns(free: Uint8Array, cols: number, rows: number, start: Cell, end: Cell | null): number {
  const neighbours = (i: number): number[] => {
    const c = i % cols;
    const out: number[] = [];
    if (c > 0 && free[i - 1] === 1) out.push(i - 1);
    if (c + 1 < cols && free[i + 1] === 1) out.push(i + 1);
    if (i >= cols && free[i - cols] === 1) out.push(i - cols);
    if (i + cols < free.length && free[i + cols] === 1) out.push(i + cols);
    return out;
  };
  const s = start.row * cols + start.col;
  const e = end === null ? -1 : end.row * cols + end.col;
  const shares: number[] = [];
  for (let leaf = 0; leaf < free.length; leaf++) {
    if (free[leaf] !== 1 || neighbours(leaf).length !== 1) continue;
    // walk from the leaf towards the junction: chain[0] is the leaf (pm), chain[m − 1] is p1
    const chain = [leaf];
    let prev = -1;
    let cur = leaf;
    for (;;) {
      const next = neighbours(cur).filter((n) => n !== prev);
      const step = next[0];
      if (next.length !== 1 || step === undefined) break;
      if (neighbours(step).length !== 2) {
        if (neighbours(step).length === 1) return corridor(chain.concat(step), s, e);
        break;
      }
      chain.push(step);
      prev = cur;
      cur = step;
    }
    const m = chain.length;
    const at = (i: number): number => (i < 0 ? -1 : chain.indexOf(i));
    const sk = at(s);
    const ek = at(e);
    // k counts from the junction: chain[m − k] is pk
    if (sk >= 0 && ek >= 0) shares.push(0);
    else if (sk >= 0) shares.push(Math.min(sk, m - sk));
    else if (ek >= 0) shares.push(Math.min(ek, m - ek));
    else shares.push(m);
  }
  const sum = shares.reduce((a, b) => a + b, 0);
  return end === null ? sum - Math.max(0, ...shares) : sum;
}

/** A room that is one corridor (`chain`, end to end): the re-entries of the best route along it. */
function corridor(chain: number[], s: number, e: number): number {
  const n = chain.length;
  const a = chain.indexOf(s);
  if (e < 0) return Math.min(a, n - 1 - a);
  const b = chain.indexOf(e);
  // out to one end, along to the other, back to the end tile: a + (n − 1) + (n − 1 − b), or mirrored
  return Math.min(a + (n - 1 - b), n - 1 - a + b);
}

/**
 * The largest k with k rows and k columns whose lanes all cross on tiles to clean: rows free over a column
 * span [c0, c1] and columns free over a row span [r0, r1], taken inside those spans. A lane cover that
 * leaves out one of those rows and one of those columns misses the tile where they cross, so it takes all
 * k rows or all k columns. Exhaustive over the spans with pruning; on rooms over BICLIQUE_MAX_TILES tiles
 * only the spans of whole free squares are tried (still a valid, weaker bound).
 */
function largestBiclique(free: Uint8Array, cols: number, rows: number): number {
  // right[i]: free tiles from i to the right, i included; down[i]: downward
  const right = new Int32Array(cols * rows);
  const down = new Int32Array(cols * rows);
  for (let r = rows - 1; r >= 0; r--)
    for (let c = cols - 1; c >= 0; c--) {
      const i = r * cols + c;
      if (free[i] !== 1) continue;
      right[i] = 1 + (c + 1 < cols ? (right[i + 1] as number) : 0);
      down[i] = 1 + (r + 1 < rows ? (down[i + cols] as number) : 0);
    }
  let best = 1;
  if (cols * rows > BICLIQUE_MAX_TILES) {
    // largest free square, by the usual dynamic programme over bottom-right corners
    const side = new Int32Array(cols * rows);
    for (let r = 0; r < rows; r++)
      for (let c = 0; c < cols; c++) {
        const i = r * cols + c;
        if (free[i] !== 1) continue;
        side[i] =
          r > 0 && c > 0
            ? 1 + Math.min(side[i - 1] as number, side[i - cols] as number, side[i - cols - 1] as number)
            : 1;
        best = Math.max(best, side[i]);
      }
    return best;
  }
  for (let c0 = 0; c0 < cols; c0++)
    for (let c1 = c0 + best; c1 < cols; c1++) {
      const width = c1 - c0 + 1;
      for (let r0 = 0; r0 < rows; r0++) {
        let okRows = 0;
        for (let r1 = r0; r1 < rows; r1++) {
          if ((right[r1 * cols + c0] as number) >= width) okRows++;
          const height = r1 - r0 + 1;
          let okCols = 0;
          for (let c = c0; c <= c1; c++) if ((down[r0 * cols + c] as number) >= height) okCols++;
          if (okCols <= best) break; // it only shrinks as the row span grows
          if (okRows > best) best = Math.min(okRows, okCols);
        }
      }
    }
  return best;
}

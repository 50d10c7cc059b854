import type { CoverageGrid } from "./coverageGrid.js";
import { fewestSegments } from "./fewestSegments.js";

/**
 * A straight stretch of tiles swept in one go: column `lane` from row `lo` to row `hi` (vertical, the robot
 * faces n or s) or row `lane` from column `lo` to column `hi` (horizontal, e or w).
 */
export interface Segment {
  readonly vertical: boolean;
  readonly lane: number;
  readonly lo: number;
  readonly hi: number;
}

/**
 * How the free space is cut into lanes: all along the columns, all along the rows, per tile so that the
 * segments are as few as possible (`fewestSegments`: a minimum cut; a wide region gets rows, a tall one
 * columns, a pillar's shadow the orientation that does not cut it), or per tile along the longer of its two
 * free runs; ties to columns or to rows.
 */
export type Decomposition = "col" | "row" | "cut-col" | "cut-row" | "mixed-col" | "mixed-row";

/** The decompositions a plan tries; rooms up to `SMALL_ROOM` tiles try the longer-run ones too. */
export const DECOMPOSITIONS: readonly Decomposition[] = ["cut-col", "cut-row", "col", "row"];
export const SMALL_DECOMPOSITIONS: readonly Decomposition[] = [...DECOMPOSITIONS, "mixed-col", "mixed-row"];
export const SMALL_ROOM = 1200;

export function tileOf(grid: CoverageGrid, s: Segment, along: number): number {
  return s.vertical ? along * grid.cols + s.lane : s.lane * grid.cols + along;
}

/** Per tile, the length of the run of free tiles through it along the rows (`vertical` false) or columns. */
function runLengths(grid: CoverageGrid, vertical: boolean): Int32Array {
  const { cols, rows, free } = grid;
  const out = new Int32Array(cols * rows);
  const lanes = vertical ? cols : rows;
  const length = vertical ? rows : cols;
  for (let lane = 0; lane < lanes; lane++) {
    let from = 0;
    for (let a = 0; a <= length; a++) {
      const i = a < length ? (vertical ? a * cols + lane : lane * cols + a) : -1;
      if (i >= 0 && free[i] === 1) continue;
      for (let b = from; b < a; b++) out[vertical ? b * cols + lane : lane * cols + b] = a - from;
      from = a + 1;
    }
  }
  return out;
}

/**
 * Which tiles are swept along the columns (1) or the rows (0), for a decomposition. Only free tiles matter.
 * `cut`: the fewest-segments labellings when already computed (one flow serves both cut decompositions).
 */
export function orientation(
  grid: CoverageGrid,
  kind: Decomposition,
  cut: { col: Uint8Array; row: Uint8Array } | null = null,
): Uint8Array {
  const n = grid.cols * grid.rows;
  const out = new Uint8Array(n);
  if (kind === "col") return out.fill(1);
  if (kind === "row") return out;
  if (kind === "cut-col" || kind === "cut-row") {
    const both = cut ?? fewestSegments(grid);
    return kind === "cut-col" ? both.col : both.row;
  }
  const across = runLengths(grid, false);
  const down = runLengths(grid, true);
  const tie = kind === "mixed-col" ? 1 : 0;
  for (let i = 0; i < n; i++) {
    const d = (down[i] as number) - (across[i] as number);
    out[i] = d > 0 ? 1 : d < 0 ? 0 : tie;
  }
  return out;
}

/**
 * The segments that sweep every todo tile of `grid`: maximal runs of free tiles with the same orientation
 * along it, cut down to the stretch from their first todo tile to their last (a run with none is left out).
 * `only`, when given, limits the todo tiles to those it marks.
 */
export function segmentsOf(grid: CoverageGrid, vertical: Uint8Array, only?: Uint8Array): Segment[] {
  const { cols, rows, free, todo } = grid;
  const out: Segment[] = [];
  for (const v of [true, false]) {
    const lanes = v ? cols : rows;
    const length = v ? rows : cols;
    for (let lane = 0; lane < lanes; lane++) {
      let first = -1;
      let last = -1;
      for (let a = 0; a <= length; a++) {
        const i = a < length ? (v ? a * cols + lane : lane * cols + a) : -1;
        const inRun = i >= 0 && free[i] === 1 && (vertical[i] === 1) === v;
        if (inRun) {
          if (todo[i] === 1 && (only === undefined || only[i] === 1)) {
            if (first < 0) first = a;
            last = a;
          }
          continue;
        }
        if (first >= 0) out.push({ vertical: v, lane, lo: first, hi: last });
        first = -1;
        last = -1;
      }
    }
  }
  return out;
}

import { FACINGS, type Facing } from "../../../../../shared/tiles.js";
import type { CoverageRoom } from "../../../../../server/cleaner/planner/lowerBound.js";
import { seededRandom } from "../../../../helpers/seededRandom.js";

/** The tiles 4-connected to (col,row) among the "1"s of `grid`, as rows of "1"/".". */
function component(grid: string[], col: number, row: number): string[] {
  const keep = grid.map((line) => [...line].map(() => "."));
  const stack = [[col, row] as const];
  while (stack.length > 0) {
    const [c, r] = stack.pop() as readonly [number, number];
    if (grid[r]?.[c] !== "1" || keep[r]?.[c] === "1") continue;
    (keep[r] as string[])[c] = "1";
    stack.push([c + 1, r], [c - 1, r], [c, r + 1], [c, r - 1]);
  }
  return keep.map((l) => l.join(""));
}

/**
 * Tiny rooms with random furniture (each tile blocked with probability `furniture`), a random start pose
 * and a random end (sometimes a cut-off one).
 */
export function tinyRooms(count: number, seed: number, furniture = 0.25): CoverageRoom[] {
  const next = seededRandom(seed);
  const pick = (n: number): number => Math.floor(next() * n);
  const out: CoverageRoom[] = [];
  while (out.length < count) {
    const cols = 1 + pick(5);
    const rows = 1 + pick(4);
    const grid = Array.from({ length: rows }, () =>
      Array.from({ length: cols }, () => (next() < furniture ? "x" : "1")).join(""),
    );
    const col = pick(cols);
    const row = pick(rows);
    if (grid[row]?.[col] !== "1") continue;
    const tiles = component(grid, col, row);
    const cells = tiles.flatMap((l, r) =>
      [...l].flatMap((ch, c) => (ch === "1" ? [{ col: c, row: r }] : [])),
    );
    if (cells.length > 11) continue;
    const end =
      next() < 0.15 ? { col: pick(cols), row: pick(rows) } : (cells[pick(cells.length)] as (typeof cells)[0]);
    out.push({ tiles, start: { col, row, facing: FACINGS[pick(4)] as Facing }, end });
  }
  return out;
}

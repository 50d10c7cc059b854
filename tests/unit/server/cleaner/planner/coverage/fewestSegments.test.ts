import { describe, expect, it } from "vitest";
import { coverageGrid } from "../../../../../../server/cleaner/planner/coverage/coverageGrid.js";
import { fewestSegments } from "../../../../../../server/cleaner/planner/coverage/fewestSegments.js";
import { segmentsOf } from "../../../../../../server/cleaner/planner/coverage/segments.js";
import { TileMap } from "../../../../../../server/cleaner/planner/TileMap.js";
import { seededRandom } from "../../../../../helpers/seededRandom.js";

/** Segments of a labelling of the free tiles (1: along the column), counted directly: runs of each kind. */
function count(rows: string[], vertical: (i: number) => boolean): number {
  const cols = (rows[0] as string).length;
  const free = (c: number, r: number) => rows[r]?.[c] === "0";
  let n = 0;
  for (let r = 0; r < rows.length; r++)
    for (let c = 0; c < cols; c++) {
      if (!free(c, r)) continue;
      const v = vertical(r * cols + c);
      // a run starts here: the tile before it along its own axis is not free or not the same orientation
      if (
        v
          ? !(free(c, r - 1) && vertical((r - 1) * cols + c))
          : !(free(c - 1, r) && !vertical(r * cols + c - 1))
      )
        n++;
    }
  return n;
}

/** The fewest segments over every labelling (2^tiles: tiny rooms only). */
function bruteForce(rows: string[]): number {
  const cols = (rows[0] as string).length;
  const tiles: number[] = [];
  rows.forEach((l, r) => [...l].forEach((ch, c) => ch === "0" && tiles.push(r * cols + c)));
  let best = Infinity;
  for (let mask = 0; mask < 1 << tiles.length; mask++) {
    const v = new Set(tiles.filter((_, k) => (mask >> k) & 1));
    best = Math.min(
      best,
      count(rows, (i) => v.has(i)),
    );
  }
  return best;
}

function room(seed: number): string[] {
  const rnd = seededRandom(seed);
  const cols = 2 + Math.floor(rnd() * 3);
  const rows = 2 + Math.floor(rnd() * 3);
  const out = Array.from({ length: rows }, (_, r) =>
    Array.from({ length: cols }, (_, c) => (r + c > 0 && rnd() < 0.25 ? "x" : "0")).join(""),
  );
  return out;
}

describe("fewestSegments (the minimum-cut decomposition)", () => {
  it("cuts 150 tiny seeded rooms into exactly the fewest segments, with both tie rules", () => {
    for (let seed = 1; seed <= 150; seed++) {
      const rows = room(seed);
      const map = TileMap.fromRows(rows);
      const grid = coverageGrid(map, { col: 0, row: 0 });
      const { col, row } = fewestSegments(grid);
      const best = bruteForce(rows);
      expect(
        count(rows, (i) => col[i] === 1),
        `seed ${seed} ${rows.join("/")}`,
      ).toBe(best);
      expect(
        count(rows, (i) => row[i] === 1),
        `seed ${seed} ${rows.join("/")}`,
      ).toBe(best);
      // segmentsOf builds exactly those segments when every free tile is to clean (none cut off)
      const zeros = rows.join("").split("0").length - 1;
      if (grid.tiles === zeros) expect(segmentsOf(grid, col).length).toBe(best);
    }
  });

  it("sweeps a wide room along its rows and a tall one along its columns; ties go the way asked", () => {
    const wide = coverageGrid(TileMap.empty(6, 2), { col: 0, row: 0 });
    expect([...fewestSegments(wide).col].every((v) => v === 0)).toBe(true);
    const tall = coverageGrid(TileMap.empty(2, 6), { col: 0, row: 0 });
    expect([...fewestSegments(tall).row].every((v) => v === 1)).toBe(true);
    // a square: rows or columns are equally few; each tie rule picks its own
    const square = coverageGrid(TileMap.empty(3, 3), { col: 0, row: 0 });
    expect([...fewestSegments(square).col].every((v) => v === 1)).toBe(true);
    expect([...fewestSegments(square).row].every((v) => v === 0)).toBe(true);
  });

  it("gives a T of two corridors one segment each", () => {
    // a corridor along row 0 and one down column 2 from it
    const rows = ["00000", "xx0xx", "xx0xx", "xx0xx"];
    const grid = coverageGrid(TileMap.fromRows(rows), { col: 0, row: 0 });
    const { col } = fewestSegments(grid);
    expect(segmentsOf(grid, col).length).toBe(2);
  });
});

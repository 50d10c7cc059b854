import { FACINGS, type Cell, type Facing } from "../../../../../shared/tiles.js";
import type { FloorRoom } from "../../../../../server/cleaner/planner/firstRunFloor.js";
import { seededRandom } from "../../../../helpers/seededRandom.js";

/**
 * Tiny rooms furnished with objects (the first-run floor's reference rooms): up to `most` boxes on the
 * tile grid, 1 to 3 tiles a side, that may overlap one another (a tile two of them block); a random start
 * pose on a free tile, the tiles to clean its 4-connected part of the free ones (at most 11), a random end
 * (sometimes a cut-off one), and at most 18 tiles to clean or to bump (the exhaustive search's limit).
 */
export function tinyFurnishedRooms(count: number, seed: number, most = 4): FloorRoom[] {
  const next = seededRandom(seed);
  const pick = (n: number): number => Math.floor(next() * n);
  const out: FloorRoom[] = [];
  while (out.length < count) {
    const cols = 1 + pick(5);
    const rows = 1 + pick(4);
    const objects: Cell[][] = Array.from({ length: pick(most + 1) }, () => {
      const w = 1 + pick(Math.min(3, cols));
      const h = 1 + pick(Math.min(3, rows));
      const x = pick(cols - w + 1);
      const y = pick(rows - h + 1);
      return Array.from({ length: w * h }, (_, k) => ({ col: x + (k % w), row: y + Math.floor(k / w) }));
    });
    const blocked = (c: number, r: number): boolean =>
      objects.some((o) => o.some((t) => t.col === c && t.row === r));
    const col = pick(cols);
    const row = pick(rows);
    if (blocked(col, row)) continue;
    const keep = new Set<string>();
    const stack: Cell[] = [{ col, row }];
    for (let t = stack.pop(); t; t = stack.pop()) {
      const key = `${t.col},${t.row}`;
      if (t.col < 0 || t.row < 0 || t.col >= cols || t.row >= rows || keep.has(key) || blocked(t.col, t.row))
        continue;
      keep.add(key);
      stack.push(
        { col: t.col + 1, row: t.row },
        { col: t.col - 1, row: t.row },
        { col: t.col, row: t.row + 1 },
        { col: t.col, row: t.row - 1 },
      );
    }
    const tiles = Array.from({ length: rows }, (_, r) =>
      Array.from({ length: cols }, (_, c) => (keep.has(`${c},${r}`) ? "1" : blocked(c, r) ? "x" : ".")).join(
        "",
      ),
    );
    const near = (c: number, r: number): boolean =>
      [
        keep.has(`${c - 1},${r}`),
        keep.has(`${c + 1},${r}`),
        keep.has(`${c},${r - 1}`),
        keep.has(`${c},${r + 1}`),
      ].some(Boolean);
    let edge = 0;
    for (let r = 0; r < rows; r++)
      for (let c = 0; c < cols; c++) if (!keep.has(`${c},${r}`) && near(c, r)) edge++;
    if (keep.size > 11 || keep.size + edge > 18) continue;
    const cells = [...keep].map((k) => {
      const [c, r] = k.split(",").map(Number) as [number, number];
      return { col: c, row: r };
    });
    const end = next() < 0.15 ? { col: pick(cols), row: pick(rows) } : (cells[pick(cells.length)] as Cell);
    out.push({ tiles, start: { col, row, facing: FACINGS[pick(4)] as Facing }, end, objects });
  }
  return out;
}

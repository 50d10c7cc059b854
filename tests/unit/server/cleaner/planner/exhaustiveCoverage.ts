import { FACINGS } from "../../../../../shared/tiles.js";
import type { CoverageRoom } from "../../../../../server/cleaner/planner/lowerBound.js";

const DC = [0, 1, 0, -1] as const;
const DR = [-1, 0, 1, 0] as const;

/**
 * The exact optimum the lower bound is judged by: breadth-first search over (tile, heading, set of tiles
 * entered) with the moves forward, backward (onto a tile to clean), turn left, turn right, one each, to
 * the first state that has entered every tile and stands on the end tile (any tile when the end is not
 * one to clean). Written apart from the bound (no lanes, no colours): only for rooms of ≤ 14 tiles.
 */
export function exhaustiveOptimum(room: CoverageRoom): number {
  const rows = room.tiles.length;
  const cols = Math.max(...room.tiles.map((r) => r.length));
  const ids = new Map<number, number>();
  room.tiles.forEach((line, r) => {
    for (let c = 0; c < line.length; c++) if (line[c] === "1") ids.set(r * cols + c, ids.size);
  });
  const n = ids.size;
  if (n > 14) throw new RangeError(`${n} tiles: too many for the exhaustive search`);
  const id = (c: number, r: number): number =>
    c < 0 || r < 0 || c >= cols || r >= rows ? -1 : (ids.get(r * cols + c) ?? -1);
  const cellOf = [...ids.entries()]
    .sort((a, b) => a[1] - b[1])
    .map(([i]) => ({ col: i % cols, row: (i / cols) | 0 }));
  const endId = id(room.end.col, room.end.row);
  const full = (1 << n) - 1;
  const stateOf = (tile: number, f: number, mask: number): number => (mask * n + tile) * 4 + f;
  const seen = new Uint8Array((full + 1) * n * 4);
  const startTile = id(room.start.col, room.start.row);
  let frontier = [stateOf(startTile, FACINGS.indexOf(room.start.facing), 1 << startTile)];
  seen[frontier[0] as number] = 1;
  for (let depth = 0; frontier.length > 0; depth++) {
    const next: number[] = [];
    for (const s of frontier) {
      const f = s & 3;
      const tile = (s >> 2) % n;
      const mask = Math.floor((s >> 2) / n);
      if (mask === full && (endId < 0 || tile === endId)) return depth;
      const { col, row } = cellOf[tile] as { col: number; row: number };
      const push = (t: number, g: number): void => {
        if (t < 0) return;
        const to = stateOf(t, g, mask | (1 << t));
        if (seen[to] === 0) {
          seen[to] = 1;
          next.push(to);
        }
      };
      push(id(col + (DC[f] as number), row + (DR[f] as number)), f);
      push(id(col - (DC[f] as number), row - (DR[f] as number)), f);
      push(tile, (f + 1) & 3);
      push(tile, (f + 3) & 3);
    }
    frontier = next;
  }
  throw new Error("no route covers the room (its tiles are not connected)");
}

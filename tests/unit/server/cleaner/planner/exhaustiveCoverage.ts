import { FACINGS, type Cell } from "../../../../../shared/tiles.js";
import type { CoverageRoom } from "../../../../../server/cleaner/planner/lowerBound.js";

const DC = [0, 1, 0, -1] as const;
const DR = [-1, 0, 1, 0] as const;

/**
 * The exact optimum the lower bound is judged by: breadth-first search over (tile, heading, set of tiles
 * entered) with the moves forward, backward (onto a tile to clean), turn left, turn right, one each, to
 * the first state that has entered every tile and stands on the end tile (any tile when the end is not
 * one to clean). Written apart from the bound (no lanes, no colours): only for rooms of ≤ 14 tiles.
 * With `bumps` (the first-run floor's offline problem), a forward or backward move into a tile of the
 * grid that is not one to clean is a failed move (one move, the robot stays), and the route must also
 * have made one into every such tile next to a tile to clean; then at most 18 tiles and such tiles.
 * With `objects` (the tiles each uniquely named object blocks: the sound floor's offline problem), the
 * failed moves need not reach every such tile, only enough that each lies in the box spanned by the tried
 * tiles of one of the objects blocking it (docs/performance.md, "The first-run floor", step 1).
 */
export function exhaustiveOptimum(
  room: CoverageRoom,
  { bumps = false, objects }: { bumps?: boolean; objects?: readonly (readonly Cell[])[] } = {},
): number {
  if (objects) bumps = true;
  const rows = room.tiles.length;
  const cols = Math.max(...room.tiles.map((r) => r.length));
  const ids = new Map<number, number>();
  room.tiles.forEach((line, r) => {
    for (let c = 0; c < line.length; c++) if (line[c] === "1") ids.set(r * cols + c, ids.size);
  });
  const n = ids.size;
  if (n > 14) throw new RangeError(`${n} tiles: too many for the exhaustive search`);
  const inGrid = (c: number, r: number): boolean => c >= 0 && r >= 0 && c < cols && r < rows;
  const id = (c: number, r: number): number => (inGrid(c, r) ? (ids.get(r * cols + c) ?? -1) : -1);
  // bit of each tile to bump (not to clean, next to one), after the n tiles' bits
  const bumpBit = new Map<number, number>();
  if (bumps)
    for (const i of ids.keys())
      for (const [dc, dr] of DC.map((d, k) => [d, DR[k] as number] as const)) {
        const c = (i % cols) + dc;
        const r = Math.floor(i / cols) + dr;
        if (inGrid(c, r) && !ids.has(r * cols + c) && !bumpBit.has(r * cols + c))
          bumpBit.set(r * cols + c, n + bumpBit.size);
      }
  const bits = n + bumpBit.size;
  if (bits > 18) throw new RangeError(`${bits} tiles to enter or bump: too many for the exhaustive search`);
  const bumpOf = (c: number, r: number): number => (inGrid(c, r) ? (bumpBit.get(r * cols + c) ?? -1) : -1);
  const cellOf = [...ids.entries()]
    .sort((a, b) => a[1] - b[1])
    .map(([i]) => ({ col: i % cols, row: (i / cols) | 0 }));
  const endId = id(room.end.col, room.end.row);
  const full = (1 << bits) - 1;
  const enough = objects ? spanning(objects, bumpBit, n, cols) : null;
  const done = (mask: number): boolean =>
    enough ? (mask & ((1 << n) - 1)) === (1 << n) - 1 && enough[mask >> n] === 1 : mask === full;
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
      if (done(mask) && (endId < 0 || tile === endId)) return depth;
      const { col, row } = cellOf[tile] as { col: number; row: number };
      // forward and backward: onto a tile to clean, or (with bumps) a failed move into a tile to bump,
      // after which the robot stands where it was; then the two turns
      for (const sign of [1, -1]) {
        const c = col + sign * (DC[f] as number);
        const r = row + sign * (DR[f] as number);
        const t = id(c, r);
        const b = bumps && t < 0 ? bumpOf(c, r) : -1;
        const to = t >= 0 ? stateOf(t, f, mask | (1 << t)) : b >= 0 ? stateOf(tile, f, mask | (1 << b)) : -1;
        if (to >= 0 && seen[to] === 0) {
          seen[to] = 1;
          next.push(to);
        }
      }
      for (const g of [(f + 1) & 3, (f + 3) & 3]) {
        const to = stateOf(tile, g, mask);
        if (seen[to] === 0) {
          seen[to] = 1;
          next.push(to);
        }
      }
    }
    frontier = next;
  }
  throw new Error("no route covers the room (its tiles are not connected)");
}

/**
 * For every set of tried tiles (bit j: the tile of bump bit n + j), 1 when each tile to bump lies in the
 * box spanned by the tried tiles of some object that blocks it. Written from the definition, tile by tile.
 */
function spanning(
  objects: readonly (readonly Cell[])[],
  bumpBit: ReadonlyMap<number, number>,
  n: number,
  cols: number,
): Uint8Array {
  const bumpTiles = [...bumpBit.entries()].map(([i, bit]) => ({
    col: i % cols,
    row: Math.floor(i / cols),
    j: bit - n,
  }));
  const blocks = (o: readonly Cell[], t: Cell): boolean => o.some((c) => c.col === t.col && c.row === t.row);
  const out = new Uint8Array(1 << bumpTiles.length);
  for (let tried = 0; tried < out.length; tried++) {
    const ok = bumpTiles.every((t) =>
      objects.some((o) => {
        if (!blocks(o, t)) return false;
        const mine = bumpTiles.filter((u) => (tried & (1 << u.j)) !== 0 && blocks(o, u));
        return (
          mine.some((u) => u.col <= t.col) &&
          mine.some((u) => u.col >= t.col) &&
          mine.some((u) => u.row <= t.row) &&
          mine.some((u) => u.row >= t.row)
        );
      }),
    );
    out[tried] = ok ? 1 : 0;
  }
  return out;
}

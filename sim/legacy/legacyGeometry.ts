import type { Cell } from "../../shared/tiles.js";
import { overlaps, type Box } from "../Box.js";

/**
 * Tile geometry for the 2018 scene conversion: rounding, clipping to the room, and which tiles the
 * converted static obstacles block. Pure functions.
 */

/** Converted coordinates are rounded to a millionth of a tile: exact enough, and readable in a scene dump. */
export function round6(v: number): number {
  return Math.round(v * 1e6) / 1e6 + 0; // + 0 turns -0 into 0
}

/**
 * The part of [from, to] inside [0, max], rounded, as a start and a length whose sum never exceeds `max`
 * (parseScene compares `x + w > cols` exactly), or null when nothing of it is inside.
 */
export function clipSpan(from: number, to: number, max: number): { start: number; size: number } | null {
  const start = round6(Math.max(0, from));
  const end = round6(Math.min(max, to));
  if (end <= start) return null;
  let size = round6(end - start);
  while (start + size > max) size -= Number.EPSILON * max;
  return { start, size };
}

/** A start for a span of `size` that keeps it inside [0, max] after rounding; size <= max. */
export function placeSpan(start: number, size: number, max: number): number {
  let s = Math.min(Math.max(0, round6(start)), max - size);
  while (s + size > max) s -= Number.EPSILON * max;
  return Math.max(0, s);
}

/**
 * The centre of the tile a sonar's beam should run along, for a coordinate `v` across the beam in a room of
 * `n` tiles. A beam on a tile border would see neither neighbour (our sonars see within half a tile,
 * strictly); the 2018 sonar saw ±1.5 world units, both of them. The border case takes the neighbour nearer
 * the middle of the room: along the edge there is usually a wall, inside is where the robot drives.
 */
export function beamCentre(v: number, n: number): number {
  const border = Math.round(v);
  let tile: number;
  if (Math.abs(v - border) < 1e-9) {
    const before = border - 1;
    if (before < 0) tile = border;
    else if (border > n - 1) tile = before;
    else tile = Math.abs(before + 0.5 - n / 2) < Math.abs(border + 0.5 - n / 2) ? before : border;
  } else {
    tile = Math.floor(v);
  }
  return Math.min(n - 1, Math.max(0, tile)) + 0.5;
}

/** The tile that contains the relative coordinate `rel` (0..1) of a room `n` tiles long. */
export function tileOf(rel: number, n: number): number {
  return Math.min(n - 1, Math.max(0, Math.floor(rel * n + 1e-9)));
}

/** The overlap test of parseScene's start-tile check (exact comparisons, no tolerance). */
export function coversTile(b: Box, cell: Cell): boolean {
  return b.x < cell.col + 1 && b.x + b.w > cell.col && b.y < cell.row + 1 && b.y + b.h > cell.row;
}

/** Tiles touched by any of the boxes, as the sim and the scene library count them (Box.overlaps). */
export class BlockedTiles {
  private readonly blocked: boolean[];

  constructor(
    readonly cols: number,
    readonly rows: number,
    boxes: readonly Box[],
  ) {
    this.blocked = new Array<boolean>(cols * rows).fill(false);
    for (const b of boxes) {
      const c0 = Math.max(0, Math.floor(b.x));
      const c1 = Math.min(cols - 1, Math.ceil(b.x + b.w));
      const r0 = Math.max(0, Math.floor(b.y));
      const r1 = Math.min(rows - 1, Math.ceil(b.y + b.h));
      for (let r = r0; r <= r1; r++)
        for (let c = c0; c <= c1; c++)
          if (overlaps({ x: c, y: r, w: 1, h: 1 }, b)) this.blocked[r * cols + c] = true;
    }
  }

  has(cell: Cell): boolean {
    return this.blocked[cell.row * this.cols + cell.col] ?? true;
  }

  /** Every tile reachable from `from` by steps n/e/s/w over free tiles, as "col,row" keys. */
  reachableFrom(from: Cell): Set<string> {
    const seen = new Set<string>([`${from.col},${from.row}`]);
    const queue: Cell[] = [from];
    for (let i = 0, cell = queue[0]; cell; cell = queue[++i]) {
      for (const [dc, dr] of [
        [1, 0],
        [-1, 0],
        [0, 1],
        [0, -1],
      ] as const) {
        const next = { col: cell.col + dc, row: cell.row + dr };
        const key = `${next.col},${next.row}`;
        if (next.col < 0 || next.row < 0 || next.col >= this.cols || next.row >= this.rows) continue;
        if (seen.has(key) || this.has(next)) continue;
        seen.add(key);
        queue.push(next);
      }
    }
    return seen;
  }
}

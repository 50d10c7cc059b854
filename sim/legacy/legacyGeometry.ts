import type { Cell } from "../../shared/tiles.js";
import type { Box } from "../Box.js";

/**
 * Tile geometry for the 2018 scene conversion: rounding, clipping to the room, placing beams. Pure
 * functions. Which tiles the converted obstacles block is the sim's own rule (sim/BlockedTiles.ts).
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

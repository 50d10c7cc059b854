import type { Cell } from "../../../../shared/tiles.js";
import { TILE_CODE, type TileMap } from "../TileMap.js";
import { FloodCache } from "./FloodCache.js";

const { free: ZERO, clean: CLEAN } = TILE_CODE;

/**
 * The room as the coverage planner sees it, one byte per tile (`row * cols + col`): `free` where the robot
 * may drive (0 and 1: a t, p or x is not planned through; a suspect is the recheck rules' business), `todo`
 * where a 0 is left that free tiles lead to from the start, `clean` where the robot has been.
 */
export interface CoverageGrid {
  readonly cols: number;
  readonly rows: number;
  readonly free: Uint8Array;
  readonly todo: Uint8Array;
  readonly clean: Uint8Array;
  /** how many todo tiles */
  readonly tiles: number;
}

/** The grid of `map` seen from `from`: a 0 the robot cannot reach over free tiles is no todo tile. */
export function coverageGrid(map: TileMap, from: Cell): CoverageGrid {
  const { cols, rows, cells } = map;
  const n = cols * rows;
  const free = new Uint8Array(n);
  const clean = new Uint8Array(n);
  for (let i = 0; i < n; i++) {
    const code = cells.charCodeAt(i);
    if (code === ZERO || code === CLEAN) free[i] = 1;
    if (code === CLEAN) clean[i] = 1;
  }
  // the start's own tile is walkable whatever the map says of it: the robot stands there
  free[from.row * cols + from.col] = 1;
  const dist = flood(free, cols, from.row * cols + from.col);
  const todo = new Uint8Array(n);
  let tiles = 0;
  for (let i = 0; i < n; i++)
    if (dist[i] !== -1 && cells.charCodeAt(i) === ZERO) {
      todo[i] = 1;
      tiles++;
    }
  return { cols, rows, free, todo, clean, tiles };
}

/** Tile distances over the tiles `free` marks, from tile `from` (-1: unreachable). */
export function flood(free: Uint8Array, cols: number, from: number): Int32Array {
  const reached = new FloodCache({ cols, rows: free.length / cols, free }, Infinity).get(from);
  const dist = new Int32Array(free.length).fill(-1);
  for (let k = 0; k < reached.tiles.length; k++) dist[reached.tiles[k] as number] = reached.dist[k] as number;
  return dist;
}

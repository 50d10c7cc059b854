import type { Cell } from "../../../../shared/tiles.js";
import { TILE_CODE, type TileMap } from "../TileMap.js";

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
  const dist = flood(free, cols, from.row * cols + from.col, new Int32Array(n));
  const todo = new Uint8Array(n);
  let tiles = 0;
  for (let i = 0; i < n; i++)
    if (dist[i] !== -1 && cells.charCodeAt(i) === ZERO) {
      todo[i] = 1;
      tiles++;
    }
  return { cols, rows, free, todo, clean, tiles };
}

/** Tile distances over the tiles `free` marks, from tile `from` (-1: unreachable); `queue` holds n entries. */
export function flood(free: Uint8Array, cols: number, from: number, queue: Int32Array): Int32Array {
  const n = free.length;
  const dist = new Int32Array(n).fill(-1);
  let head = 0;
  let tail = 0;
  dist[from] = 0;
  queue[tail++] = from;
  while (head < tail) {
    const i = queue[head++] as number;
    const d = (dist[i] as number) + 1;
    const c = i % cols;
    // the four neighbours, inline (no closure in the loop: this runs for every sweep end)
    for (let k = 0; k < 4; k++) {
      const j =
        k === 0
          ? c > 0
            ? i - 1
            : -1
          : k === 1
            ? c < cols - 1
              ? i + 1
              : -1
            : k === 2
              ? i - cols
              : i + cols;
      if (j < 0 || j >= n || free[j] !== 1 || dist[j] !== -1) continue;
      dist[j] = d;
      queue[tail++] = j;
    }
  }
  return dist;
}

import type { Cell } from "../../../shared/tiles.js";
import { isWalkableCode, type TileMap } from "./TileMap.js";

/** The flood fill's queue, kept between calls (the planner runs after every move); null while in use. */
let spare: Int32Array | null = null;

/**
 * The tiles connected to `from` through walkable tiles (0, 1, p; or those `passable` accepts), by
 * 4-neighbour flood fill: 1 in the returned mask where reachable. `from` itself always counts, whatever
 * its state (the robot stands there).
 */
export function reachable(
  map: TileMap,
  from: Cell,
  passable: (code: number) => boolean = isWalkableCode,
): Uint8Array {
  const { cols, rows, cells } = map;
  const mask = new Uint8Array(map.size);
  const queue = spare !== null && spare.length >= map.size ? spare : new Int32Array(map.size);
  spare = null;
  const start = map.index(from);
  mask[start] = 1;
  queue[0] = start;
  let head = 0;
  let tail = 1;
  const visit = (i: number): void => {
    if (mask[i] === 0 && passable(cells.charCodeAt(i))) {
      mask[i] = 1;
      queue[tail++] = i;
    }
  };
  while (head < tail) {
    const i = queue[head++] as number;
    const col = i % cols;
    if (col > 0) visit(i - 1);
    if (col < cols - 1) visit(i + 1);
    if (i >= cols) visit(i - cols);
    if (i < (rows - 1) * cols) visit(i + cols);
  }
  spare = queue;
  return mask;
}

import type { Cell } from "../../../shared/tiles.js";
import { SearchScratch } from "./SearchScratch.js";
import type { SearchGrid } from "./StateSearch.js";
import { isWalkableCode } from "./TileMap.js";

/**
 * The tiles connected to `from` through walkable tiles (0, 1, p; or those `passable` accepts), by
 * 4-neighbour flood fill: 1 in the returned mask where reachable. `from` itself always counts, whatever
 * its state (the robot stands there). `scratch` lends the queue (the planner runs after every move); `into`,
 * a mask of at least cols × rows entries to fill instead of a new one (a rollout's, reused).
 */
export function reachable(
  map: SearchGrid,
  from: Cell,
  passable: (code: number) => boolean = isWalkableCode,
  scratch: SearchScratch = new SearchScratch(),
  into?: Uint8Array,
): Uint8Array {
  const { cols, rows, codes } = map;
  const size = cols * rows;
  if (!(from.col >= 0 && from.row >= 0 && from.col < cols && from.row < rows))
    throw new RangeError(`tile (${from.col},${from.row}) is outside the ${cols}×${rows} map`);
  const mask = into ? into.fill(0, 0, size) : new Uint8Array(size);
  const queue = scratch.takeFlood(size);
  const start = from.row * cols + from.col;
  mask[start] = 1;
  queue[0] = start;
  let head = 0;
  let tail = 1;
  const visit = (i: number): void => {
    if (mask[i] === 0 && passable(codes[i] as number)) {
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
  scratch.giveBackFlood(queue);
  return mask;
}

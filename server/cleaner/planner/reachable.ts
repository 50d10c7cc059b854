import type { Cell } from "../../../shared/tiles.js";
import { SearchScratch } from "./SearchScratch.js";
import { isWalkableCode, type TileMap } from "./TileMap.js";

/**
 * The tiles connected to `from` through walkable tiles (0, 1, p; or those `passable` accepts), by
 * 4-neighbour flood fill: 1 in the returned mask where reachable. `from` itself always counts, whatever
 * its state (the robot stands there). `scratch` lends the queue (the planner runs after every move).
 */
export function reachable(
  map: TileMap,
  from: Cell,
  passable: (code: number) => boolean = isWalkableCode,
  scratch: SearchScratch = new SearchScratch(),
): Uint8Array {
  const { cols, rows, cells } = map;
  const mask = new Uint8Array(map.size);
  const queue = scratch.takeFlood(map.size);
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
  scratch.giveBackFlood(queue);
  return mask;
}

import type { Scene } from "../shared/scene.js";
import type { Cell } from "../shared/tiles.js";
import { overlaps, robotBox, type Box } from "./Box.js";

/**
 * The tiles of a cols × rows floor that boxes block: a tile is blocked when a robot standing on it would
 * overlap one (the sim's collision rule, Box.overlaps: touching is not overlapping). The ground truth of
 * what a run can clean (server/tools/groundTruth.ts) and the 2018 scene conversion both count with it.
 */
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
          if (overlaps(robotBox(c + 0.5, r + 0.5), b)) this.blocked[r * cols + c] = true;
    }
  }

  /**
   * The tiles the scene's permanent static obstacles block. Moving obstacles and static ones with an
   * `activeMs` window block nothing for good: they go away, and the floor under them must be cleaned.
   */
  static permanentIn(scene: Scene): BlockedTiles {
    const permanent = scene.staticObstacles.filter((o) => !o.activeMs);
    return new BlockedTiles(scene.room.cols, scene.room.rows, permanent);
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

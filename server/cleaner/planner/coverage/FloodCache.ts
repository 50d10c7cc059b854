import type { CoverageGrid } from "./coverageGrid.js";

/** The tiles a flood reached, nearest first, with their tile distances. */
export interface Flood {
  readonly tiles: Int32Array;
  readonly dist: Int32Array;
  /** true when the flood stopped because nothing more was reachable, not at the radius */
  readonly complete: boolean;
}

/**
 * Tile distances around obstacles from sweep ends, out to `radius` tiles only (a transition the order
 * search cares about is short; a far one is estimated), each flood kept for every decomposition one plan
 * tries (most sweep ends are the same tiles). Owns its scratch arrays: one instance per plan.
 */
export class FloodCache {
  private readonly floods = new Map<number, Flood>();
  private readonly seen: Uint32Array;
  private readonly dist: Int32Array;
  private readonly queue: Int32Array;
  private gen = 0;

  constructor(
    private readonly grid: Pick<CoverageGrid, "cols" | "rows" | "free">,
    readonly radius: number,
  ) {
    const n = grid.cols * grid.rows;
    this.seen = new Uint32Array(n);
    this.dist = new Int32Array(n);
    this.queue = new Int32Array(n);
  }

  /** The flood from `from` (cached). */
  get(from: number): Flood {
    const cached = this.floods.get(from);
    if (cached) return cached;
    const { cols, free } = this.grid;
    const n = free.length;
    const { seen, dist, queue, radius } = this;
    const gen = ++this.gen;
    let head = 0;
    let tail = 0;
    seen[from] = gen;
    dist[from] = 0;
    queue[tail++] = from;
    let complete = true;
    while (head < tail) {
      const i = queue[head++] as number;
      const di = dist[i] as number;
      if (di >= radius) {
        complete = false;
        continue;
      }
      const c = i % cols;
      // the four neighbours, inline: this runs for every sweep end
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
        if (j < 0 || j >= n || free[j] !== 1 || seen[j] === gen) continue;
        seen[j] = gen;
        dist[j] = di + 1;
        queue[tail++] = j;
      }
    }
    const tiles = queue.slice(0, tail);
    const d = new Int32Array(tail);
    for (let k = 0; k < tail; k++) d[k] = dist[tiles[k] as number] as number;
    const flood = { tiles, dist: d, complete };
    this.floods.set(from, flood);
    return flood;
  }
}

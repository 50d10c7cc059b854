import type { CoverageGrid } from "./coverageGrid.js";

/**
 * The orientation of every free tile (1: swept along its column, 0: along its row) that cuts the free space
 * into the fewest segments, exactly: a minimum s-t cut (Dinic's max flow on unit capacities).
 *
 * Why a cut: label a tile V (source side) or H (sink side). A row segment starts at an H tile whose left
 * neighbour is not an H tile, a column segment at a V tile whose upper neighbour is not a V tile, and the
 * segments are as many as their starts. Each start is one arc cut: the left neighbour l → i (cut when l is
 * V and i is H; source → i when there is no free left neighbour), i → the upper neighbour u (cut when i is V
 * and u is H; i → sink when there is none). Every labelling's cut counts exactly its segments, so a
 * minimum cut is a labelling with the fewest. Ties: `row` takes the smallest source side (as many H tiles
 * as an optimum allows), `col` the largest; one flow gives both.
 */
export function fewestSegments(grid: CoverageGrid): { col: Uint8Array; row: Uint8Array } {
  const { cols, rows, free } = grid;
  const n = cols * rows;
  const source = n;
  const sink = n + 1;
  // arcs in pairs (a, a ^ 1 its residual twin), as linked lists per node
  const maxArcs = 4 * n + 4;
  const to = new Int32Array(maxArcs);
  const cap = new Int32Array(maxArcs);
  const nextArc = new Int32Array(maxArcs);
  const headArc = new Int32Array(n + 2).fill(-1);
  let arcs = 0;
  const addArc = (u: number, v: number): void => {
    to[arcs] = v;
    cap[arcs] = 1;
    nextArc[arcs] = headArc[u] as number;
    headArc[u] = arcs++;
    to[arcs] = u;
    cap[arcs] = 0;
    nextArc[arcs] = headArc[v] as number;
    headArc[v] = arcs++;
  };
  for (let i = 0; i < n; i++) {
    if (free[i] !== 1) continue;
    const c = i % cols;
    const left = c > 0 && free[i - 1] === 1 ? i - 1 : -1;
    const up = i >= cols && free[i - cols] === 1 ? i - cols : -1;
    addArc(left >= 0 ? left : source, i);
    addArc(i, up >= 0 ? up : sink);
  }
  const level = new Int32Array(n + 2);
  const queue = new Int32Array(n + 2);
  const iter = new Int32Array(n + 2);
  const stackNode = new Int32Array(n + 2);
  const stackArc = new Int32Array(n + 2);
  for (;;) {
    // levels by breadth first over arcs with capacity left
    residualLevels(source, false, headArc, nextArc, to, cap, queue, level);
    if (level[sink] === -1) break;
    iter.set(headArc);
    // blocking flow: depth-first paths along rising levels, one unit each (every capacity is one)
    for (;;) {
      let depth = 0;
      stackNode[0] = source;
      let reached = false;
      while (depth >= 0) {
        const u = stackNode[depth] as number;
        if (u === sink) {
          reached = true;
          break;
        }
        let a = iter[u] as number;
        while (a >= 0 && !((cap[a] as number) > 0 && level[to[a] as number] === (level[u] as number) + 1))
          a = nextArc[a] as number;
        iter[u] = a;
        if (a < 0) {
          // a dead end: no path through u in this phase
          level[u] = -1;
          depth--;
          if (depth >= 0) iter[stackNode[depth] as number] = nextArc[stackArc[depth] as number] as number;
          continue;
        }
        stackArc[depth] = a;
        stackNode[++depth] = to[a] as number;
      }
      if (!reached) break;
      for (let d = 0; d < depth; d++) {
        const a = stackArc[d] as number;
        cap[a] = (cap[a] as number) - 1;
        cap[a ^ 1] = (cap[a ^ 1] as number) + 1;
      }
    }
  }
  // the smallest source side of a minimum cut: what the source still reaches; the largest: every node that
  // does not reach the sink
  const row = new Uint8Array(n);
  residualLevels(source, false, headArc, nextArc, to, cap, queue, level);
  for (let i = 0; i < n; i++) row[i] = (level[i] as number) >= 0 ? 1 : 0;
  const col = new Uint8Array(n);
  residualLevels(sink, true, headArc, nextArc, to, cap, queue, level);
  for (let i = 0; i < n; i++) col[i] = (level[i] as number) >= 0 ? 0 : 1;
  return { col, row };
}

/**
 * Breadth-first levels from `from` over arcs with capacity left, −1 where it does not reach (`backward`:
 * the nodes that reach `from`, walked backwards: an arc u → v with capacity left is the twin of the arc
 * v → u listed at v). Dinic's phases and both sides of the final cut use it.
 */
function residualLevels(
  from: number,
  backward: boolean,
  headArc: Int32Array,
  nextArc: Int32Array,
  to: Int32Array,
  cap: Int32Array,
  queue: Int32Array,
  level: Int32Array,
): void {
  level.fill(-1);
  let head = 0;
  let tail = 0;
  level[from] = 0;
  queue[tail++] = from;
  while (head < tail) {
    const u = queue[head++] as number;
    for (let a = headArc[u] as number; a >= 0; a = nextArc[a] as number) {
      const v = to[a] as number;
      if ((cap[backward ? a ^ 1 : a] as number) > 0 && level[v] === -1) {
        level[v] = (level[u] as number) + 1;
        queue[tail++] = v;
      }
    }
  }
}

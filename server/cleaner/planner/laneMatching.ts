/**
 * One more condition a set of lanes must meet besides covering every tile: it holds the row lane of tile
 * `row` or the column lane of tile `col` (tile indices r × cols + c). With one side left out the named
 * lane is forced: the condition is an edge to a vertex of its own on the other side, which a cover may
 * take instead, so the bound stays a bound (firstRunFloor's lanes that point at a blocked tile).
 */
export interface LaneCondition {
  readonly row?: number;
  readonly col?: number;
}

/**
 * A maximum matching between row lanes (maximal horizontal runs of free tiles) and column lanes, one edge
 * per free tile (its row lane and its column lane), plus one edge per extra condition: by König's theorem
 * its size is the fewest lanes that cover every tile and meet every condition (all edges stay between a
 * row side and a column side, so the graph stays bipartite). Kuhn's augmenting paths with an explicit
 * stack (a lane chain can be long).
 */
export function laneMatching(
  free: Uint8Array,
  cols: number,
  rows: number,
  extra: readonly LaneCondition[] = [],
): number {
  const rowLane = new Int32Array(cols * rows).fill(-1);
  const colLane = new Int32Array(cols * rows).fill(-1);
  let rowLanes = 0;
  let colLanes = 0;
  for (let r = 0; r < rows; r++)
    for (let c = 0; c < cols; c++) {
      const i = r * cols + c;
      if (free[i] !== 1) continue;
      rowLane[i] = c > 0 && free[i - 1] === 1 ? (rowLane[i - 1] as number) : rowLanes++;
    }
  for (let c = 0; c < cols; c++)
    for (let r = 0; r < rows; r++) {
      const i = r * cols + c;
      if (free[i] !== 1) continue;
      colLane[i] = r > 0 && free[i - cols] === 1 ? (colLane[i - cols] as number) : colLanes++;
    }
  const adjacency: number[][] = Array.from({ length: rowLanes }, () => []);
  for (let i = 0; i < free.length; i++)
    if (free[i] === 1) adjacency[rowLane[i] as number]?.push(colLane[i] as number);
  for (const { row, col } of extra) {
    const r = row === undefined ? adjacency.push([]) - 1 : (rowLane[row] as number);
    const c = col === undefined ? colLanes++ : (colLane[col] as number);
    if (r < 0 || c < 0) throw new RangeError(`a lane condition names a tile that is not free`);
    adjacency[r]?.push(c);
  }
  const rowVertices = adjacency.length;
  const partnerOfCol = new Int32Array(colLanes).fill(-1);
  const seen = new Int32Array(colLanes).fill(-1);
  let size = 0;
  for (let root = 0; root < rowVertices; root++) {
    // depth-first search for an augmenting path from row vertex `root`; `cursor` is each row's edge cursor
    const stackRow: number[] = [root];
    const stackCol: number[] = [];
    const cursor: number[] = [0];
    let found = false;
    while (stackRow.length > 0 && !found) {
      const depth = stackRow.length - 1;
      const row = stackRow[depth] as number;
      const edges = adjacency[row] as number[];
      const k = cursor[depth] as number;
      if (k >= edges.length) {
        stackRow.pop();
        cursor.pop();
        stackCol.pop();
        continue;
      }
      cursor[depth] = k + 1;
      const col = edges[k] as number;
      if (seen[col] === root) continue;
      seen[col] = root;
      stackCol[depth] = col;
      const owner = partnerOfCol[col] as number;
      if (owner < 0) found = true;
      else {
        stackRow.push(owner);
        cursor.push(0);
      }
    }
    if (!found) continue;
    for (let d = 0; d < stackRow.length; d++) partnerOfCol[stackCol[d] as number] = stackRow[d] as number;
    size++;
  }
  return size;
}

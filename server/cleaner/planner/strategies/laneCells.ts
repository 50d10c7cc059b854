import { TILE_CODE, type TileMap } from "../TileMap.js";
import type { LanePlan } from "./lanePlan.js";

const { obstacle: BLOCKED, suspect: SUSPECT, recheck: RECHECK } = TILE_CODE;

/**
 * The boustrophedon cells of the space believed free (every tile but x, t and p), along the run's lane
 * axis: a piece is a maximal run of such tiles in one lane, and a piece joins the cell of the piece
 * before it (the lane before, in lane order) when each is the other's only overlapping piece; every
 * split or merge of the free space starts a new cell. So a cell is a stack of pieces a sweep takes one
 * after the other without leaving it. Per tile its cell (blocked tiles -1), and the number of cells.
 */
export function laneCells(map: TileMap, axis: LanePlan["axis"]): { cell: Int32Array; count: number } {
  const { cols, rows, cells } = map;
  const vertical = axis === "col";
  const lanes = vertical ? cols : rows;
  const length = vertical ? rows : cols;
  const index = vertical
    ? (lane: number, at: number) => at * cols + lane
    : (lane: number, at: number) => lane * cols + at;
  const cell = new Int32Array(cols * rows).fill(-1);
  const free = (lane: number, at: number): boolean => {
    const code = cells.charCodeAt(index(lane, at));
    return code !== BLOCKED && code !== SUSPECT && code !== RECHECK;
  };
  // pieces of the previous lane: [lo, hi, cell] triples
  let before: number[] = [];
  let count = 0;
  for (let lane = 0; lane < lanes; lane++) {
    const now: number[] = [];
    for (let at = 0; at < length;) {
      if (!free(lane, at)) {
        at++;
        continue;
      }
      let hi = at;
      while (hi + 1 < length && free(lane, hi + 1)) hi++;
      now.push(at, hi, -1);
      at = hi + 1;
    }
    // overlaps between the pieces of the lane before and of this one (both lists are sorted)
    const degBefore = new Int32Array(before.length / 3);
    const degNow = new Int32Array(now.length / 3);
    const only = new Int32Array(now.length / 3).fill(-1);
    for (let i = 0, j = 0; i < before.length && j < now.length;) {
      const bLo = before[i] as number;
      const bHi = before[i + 1] as number;
      const nLo = now[j] as number;
      const nHi = now[j + 1] as number;
      if (bLo <= nHi && nLo <= bHi) {
        degBefore[i / 3] = (degBefore[i / 3] as number) + 1;
        degNow[j / 3] = (degNow[j / 3] as number) + 1;
        only[j / 3] = i / 3;
      }
      if (bHi < nHi) i += 3;
      else j += 3;
    }
    for (let j = 0; j < now.length; j += 3) {
      const k = only[j / 3] as number;
      const joins = degNow[j / 3] === 1 && degBefore[k] === 1;
      const id = joins ? (before[k * 3 + 2] as number) : count++;
      now[j + 2] = id;
      for (let at = now[j] as number; at <= (now[j + 1] as number); at++) cell[index(lane, at)] = id;
    }
    before = now;
  }
  return { cell, count };
}

import { FACING_DELTA } from "../../../shared/tiles.js";
import { laneMatching, type LaneCondition } from "./laneMatching.js";
import { lowerBound, stuckAtStart, tileGrid, type CoverageRoom, type LowerBound } from "./lowerBound.js";

/** The first-run floor and what it is made of (docs/performance.md, "The first-run floor", proves each). */
export interface FirstRunFloor {
  /** moves no first run (no map) can beat: the bound's translations + turns + bumps */
  readonly moves: number;
  /** the bound of the same room with its map known (lowerBound) */
  readonly bound: LowerBound;
  /** blocked tiles next to a tile to clean: each costs at least one failed move */
  readonly bumps: number;
  /** 90° turns: the bound's, or more when lanes must point at blocked tiles */
  readonly turns: number;
  /** the fewest lanes that cover every tile and point at every blocked tile the matching can take in */
  readonly laneCover: number;
  /** the most distinct row or column lanes that are the only way to point at some blocked tile */
  readonly forcedLanes: number;
}

/**
 * A lower bound on the moves of any run without a map that is sure to clean every reachable tile: it knows
 * the room's size but no furniture, and learns a tile is blocked only by moving into it (a failed move,
 * one published move at least). Every blocked tile next to a tile to clean must be tried (else the same run
 * misses it in the room where it is free), from one of its neighbours, along the line to it: so on top of
 * the bound, one move per such tile, and the lanes the run drives must also point at them. Pure; the grid
 * of `room.tiles` is the whole room (a character per tile, "1" on the tiles to clean).
 */
export function firstRunFloor(room: CoverageRoom): FirstRunFloor {
  const bound = lowerBound(room);
  const grid = tileGrid(room.tiles);
  const { cols, rows, free, at } = grid;
  const { start } = room;
  const { dc, dr } = FACING_DELTA[start.facing];
  const stuck = stuckAtStart(grid, start);
  // a stuck start's first phase stands on its tile along its facing: it may try the tiles ahead and behind
  const triedFirst = (c: number, r: number): boolean =>
    stuck && Math.abs(c - start.col) === Math.abs(dc) && Math.abs(r - start.row) === Math.abs(dr);
  // a lane is named by its first tile (leftmost of a row lane, topmost of a column lane)
  const rowLaneOf = (c: number, r: number): number => {
    let k = c;
    while (at(k - 1, r)) k--;
    return r * cols + k;
  };
  const colLaneOf = (c: number, r: number): number => {
    let k = r;
    while (at(c, k - 1)) k--;
    return k * cols + c;
  };
  const conditions: LaneCondition[] = [];
  let left = 0;
  let bumps = 0;
  const forcedRows = new Set<number>();
  const forcedCols = new Set<number>();
  for (let r = 0; r < rows; r++)
    for (let c = 0; c < cols; c++) {
      if (at(c, r)) continue;
      // the lanes pointing at (c, r): the row lanes that end beside it, the column lanes that end above or below
      const byRow = [c - 1, c + 1].filter((k) => at(k, r)).map((k) => r * cols + k);
      const byCol = [r - 1, r + 1].filter((k) => at(c, k)).map((k) => k * cols + c);
      if (byRow.length + byCol.length === 0) continue;
      bumps++;
      const [oneRow] = byRow;
      const [oneCol] = byCol;
      // the only lane pointing at it: a phase of its own on that lane
      if (oneCol === undefined && oneRow !== undefined && byRow.length === 1)
        forcedRows.add(rowLaneOf(oneRow % cols, r));
      if (oneRow === undefined && oneCol !== undefined && byCol.length === 1)
        forcedCols.add(colLaneOf(c, Math.floor(oneCol / cols)));
      if (triedFirst(c, r)) continue;
      left++;
      // one lane, or one of each axis, is an edge of the bipartite lane graph; more choices are left out
      if (byRow.length <= 1 && byCol.length <= 1)
        conditions.push({
          ...(oneRow === undefined ? {} : { row: oneRow }),
          ...(oneCol === undefined ? {} : { col: oneCol }),
        });
    }
  const laneCover = laneMatching(free, cols, rows, conditions);
  // the phases (runs between turns) cover the tiles and try every blocked tile; a stuck start's first phase
  // tries only the two tiles along its facing, and one tile with nothing left to try needs no turn
  const coverTurns = !stuck ? laneCover - 1 : bound.tiles === 1 && left === 0 ? 0 : laneCover;
  const forcedLanes = Math.max(forcedRows.size, forcedCols.size);
  // each forced lane of one axis is a phase of its own, and a turn or two lie before and after each of
  // them; one more when the first phase (along the start's facing) is of the other axis
  const alongRows = dc !== 0;
  const forcedTurns = Math.max(
    forcedRows.size === 0 ? 0 : 2 * forcedRows.size - (alongRows ? 2 : 1),
    forcedCols.size === 0 ? 0 : 2 * forcedCols.size - (alongRows ? 1 : 2),
  );
  const turns = Math.max(bound.turns, coverTurns, forcedTurns);
  return { moves: bound.translations + turns + bumps, bound, bumps, turns, laneCover, forcedLanes };
}

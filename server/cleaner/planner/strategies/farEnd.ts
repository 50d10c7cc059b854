import { FACING_DELTA } from "../../../../shared/tiles.js";
import type { GoalScore } from "../nearest.js";
import type { ObstacleLedger } from "../ObstacleLedger.js";
import type { SearchGrid } from "../StateSearch.js";
import { TILE_CODE, type TileMap } from "../TileMap.js";
import type { LanePlan } from "./lanePlan.js";

const { free: ZERO } = TILE_CODE;

/**
 * What a deferred goal pays on top of its score: about what trying it from the lane beside it costs (a turn,
 * the bump, the back-up, the turn back), the moves the far end's bump spares it when it fills it in.
 */
const DEFER = 4;
/**
 * How many tiles long a line of bumps must be before the tiles beyond it are deferred: along the lanes 2 (a
 * tile beside the lane is dear to try), across them 4 (the lanes' ends meet such a line where the robot turns
 * anyway, a bump each, so a deferral there must be surer to pay: a trip back when the object ends)
 */
const ALONG_LINE = 2;
const ACROSS_LINE = 4;
/**
 * A line this many tiles long or more is taken for a wall, no piece of furniture's face (the generated rooms'
 * boxes span 4 tiles at most: a 4 × 4 box bumped along one face draws a line of 4, and the way past its end is
 * free; lines of 6 or 7: fewer moves saved on the wall rooms), and a way onto a tile it defers costs more
 * (farEndGrid): CROSS, plus 1 per tile the tile lies
 * short of the first one tried (the galloping try stays the cheapest way across, however long the line), at
 * most CROSS_MAX (two tries from the lane beside: a door just past a wall's end is deferred too, and dearer
 * than that it is gone round by a longer way; furnished-50x50 3,320 moves with 7 to 9, 3,463 with 10 or more)
 */
const WALL_LINE = 5;
const CROSS = 4;
const CROSS_MAX = 8;

/**
 * The runs the far-end rule defers, each tile told to `mark` with how many tiles it lies short of the first
 * tile tried beyond it (1 for the last deferred one). For every object not seen to move whose bumped tiles lie
 * in a line one tile thick, ALONG_LINE tiles long or more along the lanes, ACROSS_LINE across them (and
 * `minLength` or more): the unknown tiles beyond each end of the line, up to as far again as the line is long,
 * all but the last (a line of 2 defers the next tile, one of 4 the next three: a galloping search, 2, 4, 8...);
 * the run of unknown tiles stops at the first that is not unknown, and with nothing unknown beyond a tile, no
 * bump could fill it in.
 */
function deferredRuns(
  map: TileMap,
  ledger: ObstacleLedger,
  axis: LanePlan["axis"],
  minLength: number,
  mark: (tile: number, short: number) => void,
): void {
  const { cols, cells } = map;
  for (const obj of ledger.objects) {
    const box = obj.box;
    if (obj.moving || !box) continue;
    const horizontal = box.minRow === box.maxRow;
    if (horizontal === (box.minCol === box.maxCol)) continue;
    const length = horizontal ? box.maxCol - box.minCol + 1 : box.maxRow - box.minRow + 1;
    if (length < Math.max(minLength, horizontal === (axis === "row") ? ALONG_LINE : ACROSS_LINE)) continue;
    const ends = horizontal
      ? ([
          [box.minCol, box.minRow, FACING_DELTA.w],
          [box.maxCol, box.minRow, FACING_DELTA.e],
        ] as const)
      : ([
          [box.minCol, box.minRow, FACING_DELTA.n],
          [box.minCol, box.maxRow, FACING_DELTA.s],
        ] as const);
    for (const [col, row, { dc, dr }] of ends) {
      const run: number[] = [];
      for (let k = 1; k <= length; k++) {
        const c = { col: col + k * dc, row: row + k * dr };
        if (!map.contains(c) || cells.charCodeAt(c.row * cols + c.col) !== ZERO) break;
        run.push(c.row * cols + c.col);
      }
      run.pop();
      run.forEach((i, k) => mark(i, run.length - k));
    }
  }
}

/** The tiles the far-end rule defers (deferredRuns; of lines `minLength` tiles long or more): 1 each. Null when none. */
export function deferredTiles(
  map: TileMap,
  ledger: ObstacleLedger,
  axis: LanePlan["axis"],
  minLength = 0,
): Uint8Array | null {
  // allocated at the first deferred tile: most decisions have none, and this runs at every one
  let out: Uint8Array | null = null;
  deferredRuns(map, ledger, axis, minLength, (i) => ((out ??= new Uint8Array(map.size))[i] = 1));
  return out;
}

/**
 * A long thin object is cheapest to learn by its ends: the tiles between two bumps of one named object are
 * filled in without a bump (RecheckPolicy.fillBox), so a wall tried tile by tile (along the lanes from the
 * lane beside it: a turn, a bump, a back-up and a turn back each; across them at every lane's end) pays for
 * each tile its far end would have given for nothing. `score` with the deferred tiles (deferredTiles) DEFER
 * dearer: the robot tries the line further on first, where a bump naming the object fills in the tiles
 * between, and a free tile is one to clean anyway. Nothing is marked that no bump proved (a bump tells
 * nothing sound beyond fillBox's box): a deferred tile stays a goal, only a later one (docs/performance.md,
 * "First runs: long thin objects").
 */
export function farEnd(
  map: TileMap,
  ledger: ObstacleLedger,
  axis: LanePlan["axis"],
  score: GoalScore,
): GoalScore {
  const deferred = deferredTiles(map, ledger, axis);
  if (deferred === null) return score;
  return (i, g, f) => {
    const s = score(i, g, f);
    return deferred[i] === 1 ? s + DEFER : s;
  };
}

/**
 * What the goal search reads with the far-end rule: the map, and a way onto a tile that a wall's line (WALL_LINE
 * tiles or more) defers dearer, forward or backward (CROSS, graded, at most CROSS_MAX). Deferring such a tile as
 * a goal is not enough: a robot beside a wall still tried it tile by tile, four or five moves a tile (a turn or
 * a backward move, the bump, the back-up, the way on), for the goals beyond it whose shortest way crossed the
 * next tile of the line (`npm run bench:moves -- --walls`: wall room 12, a strip 15 tiles long in column 6,
 * tried from column 7; room 59, a wall 26 tiles long tried backing into it from row 20 to row 4). Wall rooms
 * 1-100 49,629 → 49,139 moves, 101-300 99,344 → 98,612 (main with the close calls, against its crossings 4 more,
 * forward only, lines of 6), furnished-50x50 3,340 → 3,320; the furnished and ball rooms the same; with lines
 * of 4 or more too, ball rooms 1-100 took 100 moves more (docs/performance.md,
 * "First runs: what not knowing costs, looked at again"). The map itself when there is no such line.
 */
export function farEndGrid(map: TileMap, ledger: ObstacleLedger, axis: LanePlan["axis"]): SearchGrid {
  // allocated at the first deferred tile, as deferredTiles does
  let extra: Uint8Array | null = null;
  deferredRuns(map, ledger, axis, WALL_LINE, (i, short) => {
    extra ??= new Uint8Array(map.size);
    extra[i] = Math.max(extra[i] as number, Math.min(CROSS_MAX, CROSS + short - 1));
  });
  return extra === null
    ? map
    : { cols: map.cols, rows: map.rows, codes: map.codes, extra, extraMax: CROSS_MAX };
}

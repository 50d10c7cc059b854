import type { SearchGrid } from "../StateSearch.js";
import { TILE_CODE } from "../TileMap.js";

/**
 * Rule 3 across the lanes, along an edge, holds in rooms whose lanes are this many tiles long or more. With
 * short lanes (rooms of 6 to 8 tiles along them) a run along the wall across them took the robot past the
 * end-point early, or into furniture by it, and back: first runs, rooms 1-100, median ×1.3992 applied in
 * every room, ×1.3973 from 9 tiles; unreachable-end-6x6 46 -> 54 moves, fixed-8x8 98 -> 106 without it
 * (docs/performance.md, "First runs: along the edges")
 */
export const EDGE_LANES = 9;

const { obstacle: BLOCKED } = TILE_CODE;
/** Facing index f is FACINGS[f] (n e s w), as the searches count them. */
const DC = [0, 1, 0, -1] as const;
const DR = [-1, 0, 1, 0] as const;

/**
 * Whether a robot on (col, row) facing `f` (a FACINGS index) across the lanes drives on to the tile ahead
 * along an edge: the room's wall or a known obstacle (x) on the same side of both tiles, in a room whose
 * lanes are EDGE_LANES long or more. The one test of nextToRobot's rule 3 and of the endgame's rollout, so
 * the rollout plays the rules the run follows (one without it judged goals by routes the robot never drove).
 */
export function alongEdge(grid: SearchGrid, col: number, row: number, f: number): boolean {
  const { cols, rows, codes } = grid;
  // facing n or s across the lanes, they run along the rows: as long as the room is wide
  if ((f === 0 || f === 2 ? cols : rows) < EDGE_LANES) return false;
  const edge = (c: number, r: number): boolean =>
    c < 0 || r < 0 || c >= cols || r >= rows || codes[r * cols + c] === BLOCKED;
  const aheadCol = col + (DC[f] as number);
  const aheadRow = row + (DR[f] as number);
  for (const side of [(f + 1) & 3, (f + 3) & 3]) {
    const dc = DC[side] as number;
    const dr = DR[side] as number;
    if (edge(col + dc, row + dr) && edge(aheadCol + dc, aheadRow + dr)) return true;
  }
  return false;
}

import type { Cell } from "../../../../shared/tiles.js";
import type { GoalScore } from "../nearest.js";
import { TILE_CODE, type TileMap } from "../TileMap.js";
import type { LanePlan } from "./lanePlan.js";

const { free: ZERO, recheck: SUSPECT } = TILE_CODE;

/** The default strategy's penalties (DefaultStrategyOptions tells what each is for). */
export interface GoalPenalties {
  edge: number;
  lane: number;
  /** the first lane is the first with a 0 within this many tiles (Manhattan) of the robot, if any */
  laneReach: number;
  /** the lanes `lane` is counted for at most */
  laneCap: number;
  cross: number;
  recheck: number;
  endBonus: number;
  endTile: number;
  /** a neighbour of the end-point reached within this cost is spared endBonus */
  nearby: number;
}

/**
 * How the default strategy ranks the tiles it could drive to next (nearest's GoalScore): the path cost
 * plus penalties. A goal is a 0 that `known` marks (reachable through known free tiles: never one the map
 * encloses, nor one behind suspects), or a p to re-check.
 */
export function goalScore(
  map: TileMap,
  known: Uint8Array,
  lanes: LanePlan,
  end: Cell,
  p: GoalPenalties,
  robot: Cell,
): GoalScore {
  const { cols, rows, cells } = map;
  const { rank } = lanes;
  const vertical = lanes.axis === "col";
  // the first lane in the sweep's order that still has a reachable 0 near the robot (else anywhere): a piece
  // of an early lane left behind furniture far away does not draw the robot back from every later lane
  let firstLane = Infinity;
  let firstNear = Infinity;
  for (let i = cells.indexOf("0"); i >= 0; i = cells.indexOf("0", i + 1)) {
    if (known[i] !== 1) continue;
    const r = rank[i] as number;
    firstLane = Math.min(firstLane, r);
    const away = Math.abs((i % cols) - robot.col) + Math.abs(((i / cols) | 0) - robot.row);
    if (away <= p.laneReach) firstNear = Math.min(firstNear, r);
  }
  if (firstNear < Infinity) firstLane = firstNear;
  const endIndex = end.row * cols + end.col;
  return (i, g, f) => {
    const code = cells.charCodeAt(i);
    if (code === SUSPECT) return g + p.recheck;
    if (code !== ZERO || known[i] !== 1) return Infinity;
    const col = i % cols;
    const row = (i / cols) | 0;
    let open = 0;
    if (col > 0 && cells.charCodeAt(i - 1) === ZERO) open++;
    if (col < cols - 1 && cells.charCodeAt(i + 1) === ZERO) open++;
    if (row > 0 && cells.charCodeAt(i - cols) === ZERO) open++;
    if (row < rows - 1 && cells.charCodeAt(i + cols) === ZERO) open++;
    const across = vertical !== (f === 0 || f === 2);
    const byTheEnd = g <= p.nearby && Math.abs(col - end.col) + Math.abs(row - end.row) === 1;
    return (
      g +
      p.edge * open +
      p.lane * Math.min(p.laneCap, Math.max(0, (rank[i] as number) - firstLane)) +
      (across ? p.cross : 0) +
      (byTheEnd ? 0 : p.endBonus) +
      (i === endIndex ? p.endTile : 0)
    );
  };
}

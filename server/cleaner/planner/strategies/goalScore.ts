import type { Cell } from "../../../../shared/tiles.js";
import type { GoalScore } from "../nearest.js";
import type { SearchGrid } from "../StateSearch.js";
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
 * The first lane in the sweep's order that still has a reachable 0 near the robot (else anywhere; Infinity
 * when none), from the 0s it is shown (`add`): a piece of an early lane left behind furniture far away
 * does not draw the robot back from every later lane.
 */
export class FirstLane {
  private any = Infinity;
  private near = Infinity;

  constructor(
    private readonly cols: number,
    private readonly rank: Int32Array,
    private readonly laneReach: number,
    private readonly robot: Cell,
  ) {}

  /** Forget the 0s shown so far. */
  clear(): void {
    this.any = Infinity;
    this.near = Infinity;
  }

  add(i: number): void {
    const r = this.rank[i] as number;
    if (r < this.any) this.any = r;
    const away =
      Math.abs((i % this.cols) - this.robot.col) + Math.abs(((i / this.cols) | 0) - this.robot.row);
    if (away <= this.laneReach && r < this.near) this.near = r;
  }

  get lane(): number {
    return this.near < Infinity ? this.near : this.any;
  }
}

/**
 * How the default strategy ranks the tiles it could drive to next (nearest's GoalScore): the path cost
 * plus penalties. A goal is a 0 that `known` marks (reachable through known free tiles: never one the map
 * encloses, nor one behind suspects), or a p to re-check. The lane penalty counts from `firstLane`, which
 * its owner may move (a rollout does at each goal, over a map it mutates in place: strategies/rollout.ts).
 */
export class GoalRanking {
  firstLane = Infinity;
  readonly score: GoalScore;

  constructor(grid: SearchGrid, known: Uint8Array, lanes: LanePlan, end: Cell, p: GoalPenalties) {
    const { cols, rows, codes } = grid;
    const { rank } = lanes;
    const vertical = lanes.axis === "col";
    const endIndex = end.row * cols + end.col;
    this.score = (i, g, f) => {
      const code = codes[i];
      if (code === SUSPECT) return g + p.recheck;
      if (code !== ZERO || known[i] !== 1) return Infinity;
      const col = i % cols;
      const row = (i / cols) | 0;
      let open = 0;
      if (col > 0 && codes[i - 1] === ZERO) open++;
      if (col < cols - 1 && codes[i + 1] === ZERO) open++;
      if (row > 0 && codes[i - cols] === ZERO) open++;
      if (row < rows - 1 && codes[i + cols] === ZERO) open++;
      const across = vertical !== (f === 0 || f === 2);
      const byTheEnd = g <= p.nearby && Math.abs(col - end.col) + Math.abs(row - end.row) === 1;
      return (
        g +
        p.edge * open +
        p.lane * Math.min(p.laneCap, Math.max(0, (rank[i] as number) - this.firstLane)) +
        (across ? p.cross : 0) +
        (byTheEnd ? 0 : p.endBonus) +
        (i === endIndex ? p.endTile : 0)
      );
    };
  }
}

/** GoalRanking's score on `map`, its lane penalty counted from the first lane near the robot (FirstLane). */
export function goalScore(
  map: TileMap,
  known: Uint8Array,
  lanes: LanePlan,
  end: Cell,
  p: GoalPenalties,
  robot: Cell,
): GoalScore {
  const { cells } = map;
  const first = new FirstLane(map.cols, lanes.rank, p.laneReach, robot);
  for (let i = cells.indexOf("0"); i >= 0; i = cells.indexOf("0", i + 1)) if (known[i] === 1) first.add(i);
  const ranking = new GoalRanking(map, known, lanes, end, p);
  ranking.firstLane = first.lane;
  return ranking.score;
}

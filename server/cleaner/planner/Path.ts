import type { MoveKind } from "../../../shared/messages.js";
import { FACING_DELTA, turnLeft, turnRight, type Cell, type Pose } from "../../../shared/tiles.js";

/** The moves a plan is made of: one tile forward or backward, turn 90° left, turn 90° right. */
export type DriveMove = Extract<MoveKind, "w" | "s" | "a" | "d">;

/** What one move costs the planner; all >= 0 and forward > 0. */
export interface MoveCosts {
  readonly forward: number;
  readonly turn: number;
  /** extra cost of driving onto a p tile (a suspected obstacle): paths go round it unless it is the goal */
  readonly suspect?: number;
  /** cost of one tile backward onto a cleaned tile, > 0; absent: plans never drive backward */
  readonly backward?: number;
  /**
   * extra cost of backward onto a 0 tile, >= 0; absent: never (what is behind is not known to be free, and
   * an obstacle met backward is not re-checked where the robot stands). Never onto p, t or x.
   */
  readonly backwardUnknown?: number;
}

export const DEFAULT_COSTS: MoveCosts = { forward: 1, turn: 1 };

/** A plan: the moves in order, the pose after each move, and the total cost. */
export interface Path {
  moves: DriveMove[];
  poses: Pose[];
  cost: number;
}

/** The pose after each of `moves`, driven from `from` (a search's path, reconstructed move by move). */
export function posesAlong(from: Pose, moves: readonly DriveMove[]): Pose[] {
  const poses: Pose[] = [];
  let pose = from;
  for (const m of moves) {
    if (m === "a" || m === "d")
      pose = { ...pose, facing: m === "a" ? turnLeft(pose.facing) : turnRight(pose.facing) };
    else {
      const sign = m === "w" ? 1 : -1;
      const { dc, dr } = FACING_DELTA[pose.facing];
      pose = { ...pose, col: pose.col + sign * dc, row: pose.row + sign * dr };
    }
    poses.push({ col: pose.col, row: pose.row, facing: pose.facing });
  }
  return poses;
}

/** The tiles a path enters, in order (the pose's tile after each forward or backward move). */
export function pathCells(path: Path): Cell[] {
  const cells: Cell[] = [];
  path.moves.forEach((m, i) => {
    const p = path.poses[i];
    if ((m === "w" || m === "s") && p) cells.push({ col: p.col, row: p.row });
  });
  return cells;
}

export function assertCosts(costs: MoveCosts): void {
  if (!(costs.forward > 0) || !Number.isFinite(costs.forward))
    throw new RangeError(`the cost of a forward move must be a finite number > 0, got ${costs.forward}`);
  if (!(costs.turn >= 0) || !Number.isFinite(costs.turn))
    throw new RangeError(`the cost of a turn must be a finite number >= 0, got ${costs.turn}`);
  const suspect = costs.suspect ?? 0;
  if (!(suspect >= 0) || !Number.isFinite(suspect))
    throw new RangeError(`the extra cost of a suspected tile must be a finite number >= 0, got ${suspect}`);
  const { backward, backwardUnknown } = costs;
  if (backward !== undefined && (!(backward > 0) || !Number.isFinite(backward)))
    throw new RangeError(`the cost of a backward move must be a finite number > 0, got ${backward}`);
  if (backwardUnknown !== undefined && (!(backwardUnknown >= 0) || !Number.isFinite(backwardUnknown)))
    throw new RangeError(
      `the extra cost of backward onto an unknown tile must be a finite number >= 0, got ${backwardUnknown}`,
    );
}

import {
  FACING_DELTA,
  FACINGS,
  reverse,
  turnLeft,
  turnRight,
  type Cell,
  type Facing,
  type Pose,
} from "../../../../shared/tiles.js";
import type { ObstacleLedger } from "../ObstacleLedger.js";
import type { MoveCosts, Path } from "../Path.js";
import type { TileMap } from "../TileMap.js";
import { alongEdge } from "./alongEdge.js";
import type { StrategyDecision } from "./GoalStrategy.js";
import type { RecheckPolicy } from "./RecheckPolicy.js";

/** What the rules about the robot's own neighbourhood look at. */
export interface Surroundings {
  readonly map: TileMap;
  readonly ledger: ObstacleLedger;
  readonly pose: Pose;
  readonly end: Cell;
  /** whether the robot faces along the sweep's lanes (touring: whether the tour's next move is forward) */
  readonly alongLane: boolean;
  readonly costs: MoveCosts;
  readonly rechecks: RecheckPolicy;
  /** a whole-route tour is being followed: it decides the sweep, so rules 2 and 3 stand aside */
  readonly touring?: boolean;
  /** ms the robot stands into the tile ahead (StrategyInput.partway; absent: 0) */
  readonly partway?: number;
}

/** The tile next to `c` in heading `f`, `k` tiles on (negative: behind). */
function step(c: Cell, f: Facing, k = 1): Cell {
  const { dc, dr } = FACING_DELTA[f];
  return { col: c.col + k * dc, row: c.row + k * dr };
}

function stateOf(map: TileMap, c: Cell): string | null {
  return map.contains(c) ? map.get(c) : null;
}

function goal(to: Cell, path: Path): StrategyDecision {
  return { kind: "goal", goal: { col: to.col, row: to.row }, path };
}

function isNextTo(a: Cell, b: Cell): boolean {
  return Math.abs(a.col - b.col) + Math.abs(a.row - b.row) === 1;
}

/**
 * The default strategy's decisions that need no search, about the tiles right next to the robot, in this
 * order (null: none applies, search):
 * 1. a due suspect (p) ahead is re-checked at once, one of a moving object behind that the robot met
 *    backing into it (backward: see 4), and one beside the robot with a turn: where the robot stands it
 *    costs one or two moves, once it has swept on, a trip back;
 * 2. an uncleaned neighbour of the end-point right ahead or behind is looked at (forward, or backward): one
 *    move tells whether that way to the end-point is open (R-Obstacle), where finding out later costs a
 *    trip;
 * 3. straight on along the lane while the tile ahead is uncleaned (the boustrophedon); and across the lanes
 *    along an edge (the room's wall or a known obstacle on one side of the robot's tile and of the tile
 *    ahead, lanes of EDGE_LANES or more): the strip along a wall or a piece of furniture is swept in one run,
 *    where lane ends would leave the part of it that furniture cuts off for a trip back;
 * 4. facing a suspect (t) of an object just met, or of a moving one (touring: only where the tour goes next):
 *    wait where the robot stands for its recheck, time and no moves, rather than come back for it or drive
 *    round it (a moving object moves on; going round it cost more on the generated ball rooms). Across the
 *    lanes too on a first run: the robot faces the tile because it tried to drive onto it, and a goal beside
 *    it lies on the ball's way (a ball rolling along a row, met from the row beside, was met again at the
 *    next tile, and the next: over the 100 generated ball rooms, 129 moves more than waiting). Behind it as
 *    well, for a moving object the robot met backing into it (movingBehind): 106 moves fewer over those
 *    rooms, with the wait for a ball rolling on ahead (recedingMover) applied to backward moves too.
 */
export function nextToRobot(s: Surroundings): StrategyDecision | null {
  const { map, pose, end, costs } = s;
  const ahead = step(pose, pose.facing);
  const aheadState = stateOf(map, ahead);
  const forward = { moves: ["w" as const], poses: [{ ...pose, ...ahead }], cost: costs.forward };
  if (aheadState === "p") return goal(ahead, { ...forward, cost: costs.forward + (costs.suspect ?? 0) });
  const behind = step(pose, pose.facing, -1);
  const backward = costs.backward === undefined ? null : movingBehind(s, behind);
  if (backward === "p")
    return goal(behind, {
      moves: ["s"],
      poses: [{ ...pose, ...behind }],
      cost: (costs.backward ?? 0) + (costs.suspect ?? 0),
    });
  for (const turn of ["a", "d"] as const) {
    const facing = turn === "a" ? turnLeft(pose.facing) : turnRight(pose.facing);
    const side = step(pose, facing);
    if (stateOf(map, side) !== "p") continue;
    const poses = [
      { ...pose, facing },
      { ...side, facing },
    ];
    return goal(side, { moves: [turn, "w"], poses, cost: costs.turn + costs.forward + (costs.suspect ?? 0) });
  }
  const probeAhead = !s.touring && aheadState === "0" && isNextTo(ahead, end);
  if (
    !s.touring &&
    !probeAhead &&
    costs.backward !== undefined &&
    stateOf(map, behind) === "0" &&
    isNextTo(behind, end)
  )
    return goal(behind, { moves: ["s"], poses: [{ ...pose, ...behind }], cost: costs.backward });
  const edgeRun =
    !s.alongLane && aheadState === "0" && alongEdge(map, pose.col, pose.row, FACINGS.indexOf(pose.facing));
  if (!s.touring && aheadState === "0" && (s.alongLane || probeAhead || edgeRun)) return goal(ahead, forward);
  if (aheadState === "t") {
    const index = map.index(ahead);
    const obj = s.ledger.objectAtTile(index);
    const due = s.rechecks.dueAt(s.ledger, index);
    if (obj && !obj.fixed && (!obj.moving || ((s.alongLane || !s.touring) && due < Infinity)))
      return { kind: "wait", until: due };
  }
  if (backward === "t") return { kind: "wait", until: s.rechecks.dueAt(s.ledger, s.map.index(behind)) };
  return null;
}

/**
 * Whether the tile behind is a suspect (t or p) of a moving object that the robot last met there going
 * backward, on a first run: a ball met backing into its row rolls on, and the robot, waiting for it where
 * it stands and backing into the tile at its recheck, does not meet it again at the next tile.
 */
function movingBehind(s: Surroundings, behind: Cell): "t" | "p" | null {
  // back on its tile after the bump (the session backs up at once after a backward one); part-way ahead, the
  // robot was met on its way back onto its own tile, and the way it takes next is the search's
  if (s.touring || (s.partway ?? 0) > 0) return null;
  const state = stateOf(s.map, behind);
  if (state !== "t" && state !== "p") return null;
  const index = s.map.index(behind);
  const obj = s.ledger.objectAtTile(index);
  if (!obj || !obj.moving || obj.fixed) return null;
  if (s.ledger.lastHit(index).facing !== FACINGS.indexOf(reverse(s.pose.facing))) return null;
  if (state === "t" && s.rechecks.dueAt(s.ledger, index) === Infinity) return null;
  return state;
}

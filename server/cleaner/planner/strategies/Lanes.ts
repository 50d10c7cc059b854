import type { RoomInfo } from "../../../../shared/scene.js";
import { FACING_DELTA, type Cell, type Facing, type Pose } from "../../../../shared/tiles.js";
import { plan } from "../astar.js";
import type { MoveCosts, Path } from "../Path.js";
import type { TileMap } from "../TileMap.js";

function neighbour(c: Cell, d: Facing): Cell {
  return { col: c.col + FACING_DELTA[d].dc, row: c.row + FACING_DELTA[d].dr };
}

/**
 * Boustrophedon lanes: the robot sweeps the floor in parallel lanes, along the axis it faces at the start,
 * and steps from one lane to the next toward the far side of the room. Lanes leave no stray uncleaned tiles
 * behind, which is what makes a greedy "nearest tile" robot zig-zag back and forth.
 */
export class Lanes {
  private constructor(
    /** the two directions of travel within a lane */
    private readonly along: readonly [Facing, Facing],
    /** the two ways to the next lane, the sweep direction first */
    private readonly across: readonly [Facing, Facing],
  ) {}

  static forRoom(room: RoomInfo): Lanes {
    const vertical = room.robot.facing === "n" || room.robot.facing === "s";
    if (vertical) return new Lanes(["s", "n"], room.start.col < room.cols / 2 ? ["e", "w"] : ["w", "e"]);
    return new Lanes(["e", "w"], room.start.row < room.rows / 2 ? ["s", "n"] : ["n", "s"]);
  }

  /**
   * The next lane move while the floor around the robot is open: straight on while the tile ahead in the
   * lane is 0; else turn to the lane's uncleaned side (the longer run of 0 first); the lane is finished:
   * into the next lane. Null when no neighbouring tile is 0 (the strategy then looks further).
   */
  step(map: TileMap, pose: Pose, costs: MoveCosts): Path | null {
    const free = (c: Cell): boolean => map.contains(c) && map.get(c) === "0";
    const run = (d: Facing): number => {
      let n = 0;
      for (let c = neighbour(pose, d); free(c); c = neighbour(c, d)) n++;
      return n;
    };
    const ahead = neighbour(pose, pose.facing);
    if (this.along.includes(pose.facing) && free(ahead)) return plan(map, pose, ahead, costs);
    const [first, second] = this.along;
    const runFirst = run(first);
    const runSecond = run(second);
    if (runFirst > 0 || runSecond > 0)
      return plan(map, pose, neighbour(pose, runFirst >= runSecond ? first : second), costs);
    for (const d of this.across) if (free(neighbour(pose, d))) return plan(map, pose, neighbour(pose, d), costs);
    return null;
  }
}

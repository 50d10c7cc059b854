import type { RoomInfo } from "../../../../shared/scene.js";
import type { Facing } from "../../../../shared/tiles.js";

/**
 * Boustrophedon lanes: the floor is swept in parallel lanes along the axis the robot faces at the start,
 * lane after lane toward the far side of the room. Lane 0 is the first one swept.
 */
export class Lanes {
  private constructor(
    /** lanes are columns (the robot starts facing n or s) or rows */
    private readonly vertical: boolean,
    /** the sweep runs toward higher columns (rows) */
    private readonly forward: boolean,
    private readonly count: number,
  ) {}

  static forRoom(room: RoomInfo): Lanes {
    if (room.robot.facing === "n" || room.robot.facing === "s")
      return new Lanes(true, room.start.col < room.cols / 2, room.cols);
    return new Lanes(false, room.start.row < room.rows / 2, room.rows);
  }

  /** The lane of the tile at (col, row), in sweep order. */
  laneOf(col: number, row: number): number {
    const lane = this.vertical ? col : row;
    return this.forward ? lane : this.count - 1 - lane;
  }

  /** Does a robot facing `f` drive along its lane? */
  runsAlong(f: Facing): boolean {
    return this.vertical === (f === "n" || f === "s");
  }
}

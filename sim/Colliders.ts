import type { Scene, StaticObstacle } from "../shared/scene.js";
import { outsideFloor, overlaps, robotBox, type Box } from "./Box.js";
import { MovingObstacleTrack } from "./MovingObstacleTrack.js";

/** The collision name of the floor's edge, as in 2018. */
export const FLOOR_BORDER = "floor-border";

/**
 * Everything the robot can bump into: the floor border, the static boxes (each only inside its `activeMs`
 * window, when it has one) and the moving obstacles, checked in the 2018 order (floor, static, moving).
 */
export class Colliders {
  readonly tracks: MovingObstacleTrack[];
  private readonly cols: number;
  private readonly rows: number;
  private readonly statics: readonly StaticObstacle[];

  constructor(scene: Scene) {
    this.cols = scene.room.cols;
    this.rows = scene.room.rows;
    this.statics = scene.staticObstacles;
    this.tracks = scene.movingObstacles.map((o) => new MovingObstacleTrack(o));
  }

  /**
   * What the robot, moving from centre (x0, y0) at the previous check point t0 to (x1, y1) at t1, has come
   * to overlap, or null. Only a new overlap during the robot's own motion counts: what already overlapped it
   * at t0 is no collision (a ball that rolled over the robot at rest, a box that appeared on it), and a
   * robot at rest never collides, because only a motion is checked. This keeps away the 2018 flood of one
   * collision per frame while a moving obstacle touches a still robot.
   */
  hit(x0: number, y0: number, x1: number, y1: number, t0: number, t1: number): string | null {
    if (x0 === x1 && y0 === y1) return null;
    const before = robotBox(x0, y0);
    const after = robotBox(x1, y1);
    if (outsideFloor(after, this.cols, this.rows) && !outsideFloor(before, this.cols, this.rows)) {
      return FLOOR_BORDER;
    }
    for (const o of this.statics) {
      if (isActive(o, t1) && overlaps(after, o) && !(isActive(o, t0) && overlaps(before, o))) return o.name;
    }
    for (const tr of this.tracks) {
      if (overlaps(after, tr.boxAt(t1)) && !overlaps(before, tr.boxAt(t0))) return tr.name;
    }
    return null;
  }

  /** Names of the static obstacles that exist at sim time t. */
  activeStatics(t: number): string[] {
    return this.statics.filter((o) => isActive(o, t)).map((o) => o.name);
  }

  /** Every moving obstacle's box at sim time t. */
  movingBoxes(t: number): Array<Box & { name: string }> {
    return this.tracks.map((tr) => ({ name: tr.name, ...tr.boxAt(t) }));
  }
}

/** A static obstacle exists from activeMs[0] (inclusive) to activeMs[1] (exclusive), or always. */
export function isActive(o: StaticObstacle, t: number): boolean {
  return !o.activeMs || (t >= o.activeMs[0] && t < o.activeMs[1]);
}

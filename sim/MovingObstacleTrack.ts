import type { MovingObstacle } from "../shared/scene.js";
import type { Box } from "./Box.js";

interface Leg {
  fromX: number;
  fromY: number;
  dx: number;
  dy: number;
  length: number;
  /** distance along the path where this leg starts */
  start: number;
}

/**
 * Where a moving obstacle is at a given simulated time: it travels its path p0 → … → pn back to p0 and again,
 * at `speed` tiles/s (ping-pong through every point). A pure function of time, so runs are reproducible and
 * the position never drifts, however the time is sampled.
 */
export class MovingObstacleTrack {
  readonly name: string;
  private readonly legs: Leg[] = [];
  private readonly oneWay: number;

  constructor(private readonly spec: MovingObstacle) {
    this.name = spec.name;
    let start = 0;
    for (let i = 1; i < spec.path.length; i++) {
      const a = spec.path[i - 1];
      const b = spec.path[i];
      if (!a || !b) continue;
      const dx = b.x - a.x;
      const dy = b.y - a.y;
      const length = Math.hypot(dx, dy);
      if (length === 0) continue;
      this.legs.push({ fromX: a.x, fromY: a.y, dx, dy, length, start });
      start += length;
    }
    this.oneWay = start;
  }

  /** The box at simulated time `t` ms (t < 0 counts as 0). */
  boxAt(t: number): Box {
    const { w, h } = this.spec;
    const first = this.spec.path[0] ?? { x: 0, y: 0 };
    if (this.oneWay === 0) return { x: first.x, y: first.y, w, h };
    const travelled = (this.spec.speed * Math.max(0, t)) / 1000;
    const lap = travelled % (2 * this.oneWay);
    const s = lap <= this.oneWay ? lap : 2 * this.oneWay - lap;
    const leg = this.legAt(s);
    const f = Math.min(1, Math.max(0, (s - leg.start) / leg.length));
    return { x: leg.fromX + leg.dx * f, y: leg.fromY + leg.dy * f, w, h };
  }

  private legAt(s: number): Leg {
    let found = this.legs[0] as Leg;
    for (const leg of this.legs) {
      if (leg.start > s) break;
      found = leg;
    }
    return found;
  }
}

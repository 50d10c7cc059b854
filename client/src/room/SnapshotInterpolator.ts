import type { SimSnapshot } from "../../../shared/state.js";
import type { MovingBox } from "./MovingObstacles.js";

export interface RoomSample {
  robot: { x: number; y: number; heading: number };
  moving: MovingBox[];
}

interface Entry {
  at: number;
  snapshot: SimSnapshot;
}

/**
 * Smooth motion from snapshots that arrive ~20 times a second (more when the simulation runs faster than
 * real time): the view is drawn a little in the past and blends the two snapshots around that instant, so
 * the robot glides at display rate instead of jumping from one snapshot to the next. The delay follows the
 * arrival rate (about two intervals), so a fast stream lags less. Pure: the caller passes the local time
 * (performance.now()).
 */
export class SnapshotInterpolator {
  private entries: Entry[] = [];
  private interval = 50; // ms between arrivals, smoothed

  constructor(
    private readonly minDelayMs = 30,
    private readonly maxDelayMs = 200,
    private readonly capacity = 64,
  ) {}

  /** How far in the past the view is drawn, ms. */
  get delayMs(): number {
    return Math.min(this.maxDelayMs, Math.max(this.minDelayMs, 2.2 * this.interval));
  }

  push(snapshot: SimSnapshot, at: number): void {
    const last = this.entries[this.entries.length - 1];
    // Simulated time going backwards means the simulator restarted: forget the old run.
    if (last && snapshot.t < last.snapshot.t) this.entries = [];
    // A pause (nothing moving, so nothing sent) says nothing about the rate.
    const gap = last ? at - last.at : Infinity;
    if (gap < 500) this.interval += (gap - this.interval) * 0.1;
    this.entries.push({ at, snapshot });
    if (this.entries.length > this.capacity) this.entries.splice(0, this.entries.length - this.capacity);
  }

  /**
   * Replace everything with one snapshot, drawn exactly from now on (a replay seeking to a moment): no
   * blending from where the view was, which may be far away in time.
   */
  jumpTo(snapshot: SimSnapshot, at: number): void {
    this.entries = [{ at, snapshot }];
  }

  /**
   * True when a frame drawn at `now` shows the newest snapshot exactly, so frames drawn later would look the
   * same until another snapshot arrives: the render loop may stop.
   */
  settled(now: number): boolean {
    const last = this.entries[this.entries.length - 1];
    return !last || this.entries.length === 1 || now - this.delayMs >= last.at;
  }

  latest(): SimSnapshot | null {
    return this.entries[this.entries.length - 1]?.snapshot ?? null;
  }

  sample(now: number): RoomSample | null {
    const renderAt = now - this.delayMs;
    const last = this.entries[this.entries.length - 1];
    if (!last) return null;
    if (renderAt >= last.at) return exact(last.snapshot);
    let i = this.entries.length - 1;
    while (i > 0 && (this.entries[i - 1] as Entry).at > renderAt) i--;
    const after = this.entries[i] as Entry;
    const before = this.entries[i - 1];
    if (!before) return exact(after.snapshot);
    // Drop what is too old to be drawn again.
    if (i > 1) this.entries.splice(0, i - 1);
    const span = after.at - before.at;
    const f = span <= 0 ? 1 : Math.min(1, Math.max(0, (renderAt - before.at) / span));
    return blend(before.snapshot, after.snapshot, f);
  }
}

function exact(s: SimSnapshot): RoomSample {
  return {
    robot: { x: s.robot.x, y: s.robot.y, heading: s.robot.heading },
    moving: s.moving.map((m) => ({ ...m })),
  };
}

function blend(a: SimSnapshot, b: SimSnapshot, f: number): RoomSample {
  const lerp = (p: number, q: number) => p + (q - p) * f;
  const from = new Map(a.moving.map((m) => [m.name, m]));
  return {
    robot: {
      x: lerp(a.robot.x, b.robot.x),
      y: lerp(a.robot.y, b.robot.y),
      heading: a.robot.heading + shortestTurn(a.robot.heading, b.robot.heading) * f,
    },
    moving: b.moving.map((m) => {
      const p = from.get(m.name) ?? m;
      return { name: m.name, x: lerp(p.x, m.x), y: lerp(p.y, m.y), w: m.w, h: m.h };
    }),
  };
}

/** Signed degrees from `a` to `b` the short way round (-180, 180]. */
export function shortestTurn(a: number, b: number): number {
  const d = ((((b - a) % 360) + 540) % 360) - 180;
  return d === -180 ? 180 : d;
}

import type { SonarSpec } from "../shared/scene.js";
import { beamDistance } from "../shared/sonarBeam.js";
import type { SimEvent, SonarAxis, SonarReadout } from "./simTypes.js";

/** Sonar reports while the distance keeps changing are spaced at least this far apart (sim ms). */
export const SONAR_MIN_INTERVAL_MS = 100;

export interface SonarMemory {
  name: string;
  reported: number | null;
  reportedAt: number | null;
}

interface Channel {
  spec: SonarSpec;
  axis: SonarAxis;
  /** what the robot's centre gives right now */
  current: number | null;
  /** what was last reported (the initial state counts as reported: clients ask for it on connect) */
  reported: number | null;
  reportedAt: number;
}

/**
 * The room's fixed sonars. A sonar sees the robot when the robot's centre lies within half a tile of its
 * beam (the ray from the sonar in its facing direction), strictly, so a robot in the next column is not
 * seen; the distance is measured along the beam to the centre, in tiles, rounded to 0.01. Sonars are never
 * occluded: ARCHITECTURE.md keeps the beams free of obstacles.
 */
export class SonarBank {
  private readonly channels: Channel[];

  constructor(specs: readonly SonarSpec[], x: number, y: number) {
    this.channels = specs.map((spec) => {
      const d = measure(spec, x, y);
      return {
        spec,
        axis: spec.facing === "n" || spec.facing === "s" ? "y" : "x",
        current: d,
        reported: d,
        reportedAt: Number.NEGATIVE_INFINITY,
      };
    });
  }

  /**
   * Re-measure at sim time `at` and return the reports due: entering the beam, leaving it (distance null),
   * a changed distance at most every SONAR_MIN_INTERVAL_MS, and one report whenever the robot comes to
   * rest inside a beam.
   */
  update(at: number, x: number, y: number, cameToRest: boolean): SimEvent[] {
    const out: SimEvent[] = [];
    for (const ch of this.channels) {
      const d = measure(ch.spec, x, y);
      ch.current = d;
      const prev = ch.reported;
      let due: boolean;
      if (d === null || prev === null) due = d !== prev;
      else if (cameToRest) due = !(d === prev && ch.reportedAt === at);
      else due = d !== prev && at - ch.reportedAt >= SONAR_MIN_INTERVAL_MS;
      if (!due) continue;
      ch.reported = d;
      ch.reportedAt = at;
      out.push({ type: "sonar", at, name: ch.spec.name, distance: d, axis: ch.axis });
    }
    return out;
  }

  /**
   * What each sonar last reported and when (null: never, the initial state): the throttle's memory, which a
   * world restored from a recording must have too.
   */
  memory(): SonarMemory[] {
    return this.channels.map((ch) => ({
      name: ch.spec.name,
      reported: ch.reported,
      reportedAt: Number.isFinite(ch.reportedAt) ? ch.reportedAt : null,
    }));
  }

  /** Take back what memory() gave, and re-measure at (x, y); sonars not listed keep theirs. */
  restore(memory: readonly SonarMemory[], x: number, y: number): void {
    for (const ch of this.channels) {
      ch.current = measure(ch.spec, x, y);
      const m = memory.find((s) => s.name === ch.spec.name);
      if (!m) continue;
      ch.reported = m.reported;
      ch.reportedAt = m.reportedAt ?? Number.NEGATIVE_INFINITY;
    }
  }

  /** Every sonar with its current distance (null when the beam is empty). */
  readouts(): SonarReadout[] {
    return this.channels.map((ch) => ({ name: ch.spec.name, distance: ch.current, axis: ch.axis }));
  }
}

/** Distance along the beam from the sonar to the robot's centre, or null when the beam misses the robot. */
export const measure: (spec: SonarSpec, x: number, y: number) => number | null = beamDistance;

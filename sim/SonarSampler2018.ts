import type { Timer } from "../shared/clock.js";
import type { SimFrame } from "../shared/protocol/frames.js";
import { SONAR_INTERVAL_2018_MS, sonarFrame2018 } from "./frames2018.js";
import type { SimRunner } from "./SimRunner.js";

/**
 * The sonars as 2018 clients heard them. The 2018 page checked every sonar at every animation frame, moving
 * or not, and let one report per sonar through every 0.8 s: a robot in a beam was reported every 0.8 s for as
 * long as it stayed there, at rest too, with the distance of that moment, and nothing was said when it left.
 * This does the same on the sim's clock: `poke` when the robot may have entered a beam (a sonar event, a
 * snapshot, a 2018 client arriving) reports at once if 0.8 s have passed since that sonar's last report,
 * else when they have; then again every 0.8 s while the beam holds the robot. Like 2018's, the limit is per
 * sonar and shared by every 2018 client. Timers exist only while a beam holds the robot and `stop` has not
 * been called (the server stops it when no 2018 client is left).
 */
export class SonarSampler2018 {
  /** clock time of each sonar's last report: the clock never goes back, the sim time does at a carry-back */
  private readonly lastAt = new Map<string, number>();
  private readonly timers = new Map<string, Timer>();

  constructor(
    private readonly runner: SimRunner,
    private readonly send: (frame: SimFrame) => void,
  ) {}

  /** Every sonar of the room may see the robot now. */
  pokeAll(): void {
    for (const s of this.runner.world.scene.sonars) this.poke(s.name);
  }

  /** `name` may see the robot now: report it now or as soon as its 0.8 s have passed. */
  poke(name: string): void {
    if (this.timers.has(name)) return; // a report is already due
    const last = this.lastAt.get(name);
    const wait = last === undefined ? 0 : last + SONAR_INTERVAL_2018_MS - this.runner.simClock.now();
    if (wait <= 0) this.sample(name);
    else this.schedule(name, wait);
  }

  /** Cancel every pending report (no 2018 client is left to hear it). */
  stop(): void {
    for (const timer of this.timers.values()) timer.cancel();
    this.timers.clear();
  }

  private sample(name: string): void {
    if (!this.runner.isRunning()) return;
    const spec = this.runner.world.scene.sonars.find((s) => s.name === name);
    const distance = this.runner.world.sonarState().find((s) => s.name === name)?.distance ?? null;
    if (spec === undefined || distance === null) return; // quiet until the robot is seen again
    this.lastAt.set(name, this.runner.simClock.now());
    this.send(sonarFrame2018(spec, distance));
    this.schedule(name, SONAR_INTERVAL_2018_MS);
  }

  private schedule(name: string, ms: number): void {
    const timer = this.runner.simClock.timeout(ms, () => {
      this.timers.delete(name);
      this.sample(name);
    });
    this.timers.set(name, timer);
  }
}

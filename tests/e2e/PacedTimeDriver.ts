import { setTimeout as wallDelay } from "node:timers/promises";
import type { VirtualClock } from "../../shared/clock.js";
import type { InFlightCounter } from "../../server/InFlightCounter.js";
import { VirtualTimeDriver } from "../../server/tools/VirtualTimeDriver.js";

/** Wall ms behind the pace after which the world stops trying to catch up (a stall is lost, not replayed). */
const MAX_LAG_MS = 50;
/** Wall ms between looks while no timer is pending at all (nothing runs; the sim ticks whenever it is up). */
const IDLE_LOOK_MS = 20;

/**
 * The browser tests' time: a VirtualClock moved `speed` times faster than the wall clock, as RealClock at
 * SIM_SPEED would, except that a timer fires only when the system is quiet (VirtualTimeDriver.settle: no
 * message on its way between the components). On RealClock a busy machine broke runs at a high SIM_SPEED:
 * a stall of 5 s / SIM_SPEED of wall time let the cleaner's move timeout fire before the sim's move-done had
 * reached it (robot-lost), and a carry-back's wait for the sim ran out the same way. Here the move-done is
 * always delivered first, and time the process loses to a stall is lost to the world too (it pauses), so a
 * run to done ends the same way on an idle and on a loaded machine, only later.
 */
export class PacedTimeDriver {
  private readonly settler: VirtualTimeDriver;
  private stopped = false;
  private held = false;
  private readonly loop: Promise<void>;

  constructor(
    private readonly clock: VirtualClock,
    inFlight: Pick<InFlightCounter, "activity" | "count">,
    private readonly speed: number,
  ) {
    if (!(speed > 0)) throw new RangeError(`speed must be > 0, got ${speed}`);
    this.settler = new VirtualTimeDriver({ clock, inFlight });
    this.loop = this.run();
  }

  /**
   * Hold time still while `read` runs, then go on at the pace: messages are still delivered and answered
   * (START is accepted, the phase changes), but no timer fires, so a run cannot move on while a page is
   * read in the middle of it.
   */
  async whileHeld<T>(read: () => Promise<T>): Promise<T> {
    this.held = true;
    try {
      return await read();
    } finally {
      this.held = false;
    }
  }

  /** Stop moving time; resolves once the loop has let go (no timer of its own left). */
  async stop(): Promise<void> {
    this.stopped = true;
    await this.loop;
  }

  private async run(): Promise<void> {
    // the pace: virtual time `anchorAt` is due at wall time `anchorWall`
    let anchorWall = Date.now();
    let anchorAt = this.clock.now();
    while (!this.stopped) {
      await this.settler.settle();
      const next = this.clock.nextAt();
      if (next === null || this.held) {
        await wallDelay(IDLE_LOOK_MS);
        anchorWall = Date.now();
        anchorAt = this.clock.now();
        continue;
      }
      const wait = anchorWall + (next - anchorAt) / this.speed - Date.now();
      if (wait > 0) {
        // a message may schedule an earlier timer meanwhile: look again after at most one idle look
        await wallDelay(Math.min(wait, IDLE_LOOK_MS));
        continue;
      }
      if (-wait > MAX_LAG_MS) {
        anchorWall = Date.now();
        anchorAt = next;
      }
      this.clock.advanceTo(next);
    }
  }
}

import type { ClockSet } from "../../shared/messages.js";
import { formatTimeOfDay, parseTimeOfDay } from "./timeOfDay.js";
import { VirtualSensor, type VirtualSensorOptions } from "./VirtualSensor.js";

export interface VirtualClockSensorOptions extends VirtualSensorOptions {
  /** time of day at start, ms since midnight */
  startMs: number;
}

/**
 * A simulated wall clock: publishes sensorEvent(clock, "HH:MM:SS") every second. It runs from a set time on
 * the injected clock, so at SIM_SPEED 10 it runs ten times faster, and in tests it follows virtual time.
 */
export class VirtualClockSensor extends VirtualSensor<"clock"> {
  private base: number;
  private setAt: number;

  constructor(opts: VirtualClockSensorOptions) {
    super("clock", opts);
    this.base = opts.startMs;
    this.setAt = opts.clock.now();
  }

  /** the current time of day as HH:MM:SS */
  get current(): string {
    return formatTimeOfDay(this.base + (this.opts.clock.now() - this.setAt));
  }

  set(time: string): void {
    this.base = parseTimeOfDay(time);
    this.setAt = this.opts.clock.now();
    this.opts.logger.info({ time }, "clock set");
    this.publish();
  }

  protected onSet(msg: ClockSet): void {
    this.set(msg.time);
  }
}

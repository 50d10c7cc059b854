import type { Clock, Timer } from "../../shared/clock.js";
import type { Logger } from "../../shared/logger.js";
import type { ClockReading } from "../../shared/messages.js";
import { topics } from "../../shared/topics.js";
import type { MqttBus } from "../mqtt/MqttBus.js";
import { formatTimeOfDay, parseTimeOfDay } from "./timeOfDay.js";

export interface VirtualClockSensorOptions {
  bus: Pick<MqttBus, "subscribe" | "send">;
  clock: Clock;
  logger: Logger;
  /** time of day at start, ms since midnight */
  startMs: number;
  periodMs?: number;
}

/**
 * A simulated wall clock: publishes sensorEvent(clock, "HH:MM:SS") every second. It runs from a set time on
 * the injected clock, so at SIM_SPEED 10 it runs ten times faster, and in tests it follows virtual time.
 */
export class VirtualClockSensor {
  private base: number;
  private setAt: number;
  private timer: Timer | null = null;

  constructor(private readonly opts: VirtualClockSensorOptions) {
    this.base = opts.startMs;
    this.setAt = opts.clock.now();
  }

  async start(): Promise<void> {
    await this.opts.bus.subscribe(topics.deviceSet("clock"), (msg) => this.set(msg.time));
    this.timer = this.opts.clock.interval(this.opts.periodMs ?? 1000, () => this.publish());
    this.publish();
  }

  stop(): void {
    this.timer?.cancel();
    this.timer = null;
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

  private publish(): void {
    const reading: ClockReading = {
      origin: "clock",
      value: this.current,
      ts: Math.round(this.opts.clock.now()),
    };
    this.opts.bus.send(topics.sensor("clock"), reading, { retain: true });
  }
}

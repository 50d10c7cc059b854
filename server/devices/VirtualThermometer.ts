import type { Clock, Timer } from "../../shared/clock.js";
import type { Logger } from "../../shared/logger.js";
import type { ThermometerReading } from "../../shared/messages.js";
import { topics } from "../../shared/topics.js";
import type { MqttBus } from "../mqtt/MqttBus.js";
import { constantProfile, MAX_CELSIUS, MIN_CELSIUS, type ThermometerProfile } from "./ThermometerProfile.js";

export interface VirtualThermometerOptions {
  bus: Pick<MqttBus, "subscribe" | "send">;
  clock: Clock;
  logger: Logger;
  /** °C, the constant profile's value (ignored when `profile` is given) */
  initial?: number;
  /** how the temperature moves with time (constant, ramp, CSV); default constant at `initial` */
  profile?: ThermometerProfile;
  periodMs?: number;
}

/**
 * A simulated thermometer: publishes sensorEvent(thermometer, V) every second, following its profile on the
 * injected clock. Setting a value (console, `ddr/devices/thermometer/set`) shifts the profile so it passes
 * through that value now and goes on from there: a constant stays at it, a ramp keeps ramping from it.
 */
export class VirtualThermometer {
  private readonly profile: ThermometerProfile;
  private readonly startedAt: number;
  /** the last set value and when, on the profile's time line (null: never set) */
  private setPoint: { value: number; elapsed: number } | null = null;
  private timer: Timer | null = null;

  constructor(private readonly opts: VirtualThermometerOptions) {
    this.profile = opts.profile ?? constantProfile(opts.initial ?? 21.5);
    this.startedAt = opts.clock.now();
  }

  async start(): Promise<void> {
    await this.opts.bus.subscribe(topics.deviceSet("thermometer"), (msg) => this.set(msg.value));
    this.timer = this.opts.clock.interval(this.opts.periodMs ?? 1000, () => this.publish());
    this.publish();
  }

  stop(): void {
    this.timer?.cancel();
    this.timer = null;
  }

  /** °C now; right after a set, exactly the value set (the console waits for that reading) */
  get current(): number {
    const elapsed = this.opts.clock.now() - this.startedAt;
    const { profile, setPoint } = this;
    const raw = setPoint
      ? setPoint.value + (profile.valueAt(elapsed) - profile.valueAt(setPoint.elapsed))
      : profile.valueAt(elapsed);
    return Math.min(MAX_CELSIUS, Math.max(MIN_CELSIUS, raw));
  }

  set(value: number): void {
    this.setPoint = { value, elapsed: this.opts.clock.now() - this.startedAt };
    this.opts.logger.info({ value, profile: this.profile.kind }, "thermometer set");
    this.publish();
  }

  private publish(): void {
    const reading: ThermometerReading = {
      origin: "thermometer",
      value: this.current,
      ts: Math.round(this.opts.clock.now()),
    };
    this.opts.bus.send(topics.sensor("thermometer"), reading, { retain: true });
  }
}

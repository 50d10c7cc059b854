import type { ThermometerSet } from "../../shared/messages.js";
import { constantProfile, MAX_CELSIUS, MIN_CELSIUS, type ThermometerProfile } from "./ThermometerProfile.js";
import { VirtualSensor, type VirtualSensorOptions } from "./VirtualSensor.js";

export interface VirtualThermometerOptions extends VirtualSensorOptions {
  /** °C, the constant profile's value (ignored when `profile` is given) */
  initial?: number;
  /** how the temperature moves with time (constant, ramp, CSV); default constant at `initial` */
  profile?: ThermometerProfile;
}

/**
 * A simulated thermometer: publishes sensorEvent(thermometer, V) every second, following its profile on the
 * injected clock. Setting a value (console, `ddr/devices/thermometer/set`) shifts the profile so it passes
 * through that value now and goes on from there: a constant stays at it, a ramp keeps ramping from it.
 */
export class VirtualThermometer extends VirtualSensor<"thermometer"> {
  private readonly profile: ThermometerProfile;
  private readonly startedAt: number;
  /** the last set value and when, on the profile's time line (null: never set) */
  private setPoint: { value: number; elapsed: number } | null = null;

  constructor(opts: VirtualThermometerOptions) {
    super("thermometer", opts);
    this.profile = opts.profile ?? constantProfile(opts.initial ?? 21.5);
    this.startedAt = opts.clock.now();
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

  protected onSet(msg: ThermometerSet): void {
    this.set(msg.value);
  }
}

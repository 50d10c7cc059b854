import type { Clock, Timer } from "../../shared/clock.js";
import type { Logger } from "../../shared/logger.js";
import { ThermometerSetSchema, type ThermometerReading } from "../../shared/messages.js";
import { topics } from "../../shared/topics.js";
import type { MqttBus } from "../mqtt/MqttBus.js";

export interface VirtualThermometerOptions {
  bus: MqttBus;
  clock: Clock;
  logger: Logger;
  /** °C */
  initial: number;
  periodMs?: number;
}

/** A simulated thermometer: publishes sensorEvent(thermometer, V) every second; settable over MQTT. */
export class VirtualThermometer {
  private value: number;
  private timer: Timer | null = null;

  constructor(private readonly opts: VirtualThermometerOptions) {
    this.value = opts.initial;
  }

  async start(): Promise<void> {
    await this.opts.bus.subscribe(topics.deviceSet("thermometer"), ThermometerSetSchema, (msg) => this.set(msg.value));
    this.timer = this.opts.clock.interval(this.opts.periodMs ?? 1000, () => this.publish());
    this.publish();
  }

  stop(): void {
    this.timer?.cancel();
    this.timer = null;
  }

  get current(): number {
    return this.value;
  }

  set(value: number): void {
    this.value = value;
    this.opts.logger.info({ value }, "thermometer set");
    this.publish();
  }

  private publish(): void {
    const reading: ThermometerReading = {
      origin: "thermometer",
      value: this.value,
      ts: Math.round(this.opts.clock.now()),
    };
    this.opts.bus.send(topics.sensor("thermometer"), reading, { retain: true });
  }
}

import type { Clock, Timer } from "../../shared/clock.js";
import type { Logger } from "../../shared/logger.js";
import type { Topic, TopicInput, TopicPayload } from "../../shared/topicTable.js";
import { topics } from "../../shared/topics.js";
import type { MqttBus } from "../mqtt/MqttBus.js";

/** The house's sensors that have a simulated twin a console can set. */
export type SettableSensor = "thermometer" | "clock";

export interface VirtualSensorOptions {
  bus: Pick<MqttBus, "subscribe" | "send">;
  clock: Clock;
  logger: Logger;
  /** how often the reading goes out, ms of the injected clock (default 1000) */
  periodMs?: number;
}

/**
 * A reading that goes out every second is published at QoS 0: the next one replaces it within the period, and
 * retained the broker keeps the latest for who subscribes later, so an acknowledgement and a delivery that
 * would be retried make nothing surer; they were 2 of each reading's 4 MQTT packets (in the furnished 20×20
 * `npm run simulate` run, 1,156 readings). Commands, events and states stay QoS 1.
 */
export const SENSOR_QOS = 0;

/**
 * What the simulated thermometer and clock share: between `start()` and `stop()` the reading goes out
 * retained on `ddr/sensors/{sensor}` every period of the injected clock (and at once when set), and a set
 * from the console's devices panel arrives on `ddr/devices/{sensor}/set`. A subclass says what the value is
 * now and what a set does.
 */
export abstract class VirtualSensor<S extends SettableSensor> {
  private timer: Timer | null = null;

  protected constructor(
    private readonly sensor: S,
    protected readonly opts: VirtualSensorOptions,
  ) {}

  async start(): Promise<void> {
    await this.opts.bus.subscribe(topics.deviceSet(this.sensor), (msg) => this.onSet(msg));
    this.timer = this.opts.clock.interval(this.opts.periodMs ?? 1000, () => this.publish());
    this.publish();
  }

  stop(): void {
    this.timer?.cancel();
    this.timer = null;
  }

  /** the reading's value now */
  abstract get current(): TopicInput<S>["value"];

  /** a set from the console's devices panel, already validated by the set topic's schema */
  protected abstract onSet(msg: TopicPayload<`${S}Set`>): void;

  protected publish(): void {
    const reading = { origin: this.sensor, value: this.current, ts: Math.round(this.opts.clock.now()) };
    // a settable sensor's topic is its own table entry (topics.sensor: only sonars share one), which
    // TypeScript cannot see through the conditional type while S is generic
    const topic = topics.sensor(this.sensor) as Topic<S>;
    this.opts.bus.send(topic, reading as TopicInput<S>, { retain: true, qos: SENSOR_QOS });
  }
}

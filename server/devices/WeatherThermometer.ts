import axios, { type AxiosInstance } from "axios";
import type { Clock, Timer } from "../../shared/clock.js";
import type { Logger } from "../../shared/logger.js";
import type { ThermometerReading } from "../../shared/messages.js";
import { topics } from "../../shared/topics.js";
import type { MqttBus } from "../mqtt/MqttBus.js";
import { openMeteoUrl, parseOpenMeteo } from "./openMeteo.js";
import { SENSOR_QOS } from "./VirtualSensor.js";

export interface WeatherThermometerOptions {
  bus: Pick<MqttBus, "subscribe" | "send">;
  clock: Clock;
  logger: Logger;
  /** the Open-Meteo forecast endpoint (a local fixture in tests) */
  url: string;
  latitude: number;
  longitude: number;
  /** clock ms between two questions to the API */
  pollMs: number;
  /** clock ms before a question is abandoned */
  timeoutMs?: number;
  /** a value older than this is not published any more, so the cleaner sees a silent sensor (default 3 polls) */
  maxAgeMs?: number;
  /** clock ms between two readings published */
  periodMs?: number;
}

/**
 * A real temperature source: the current temperature of a place from the Open-Meteo weather API, asked every
 * `pollMs` and published as sensorEvent(thermometer, V) every second like the virtual one. While the API
 * fails the last value is kept; once it is older than `maxAgeMs` nothing is published, so the cleaner's
 * sensor timeout stops a run instead of trusting stale weather. It cannot be set from the console.
 */
export class WeatherThermometer {
  private readonly http: AxiosInstance = axios.create({ responseType: "text", validateStatus: () => true });
  private value: { celsius: number; at: number } | null = null;
  private pollTimer: Timer | null = null;
  private publishTimer: Timer | null = null;
  private controller: AbortController | null = null;
  private polling: Promise<void> | null = null;
  private lastError: string | null = null;
  private stopped = true;

  constructor(private readonly opts: WeatherThermometerOptions) {}

  /** API questions in flight (0 or 1) */
  get pending(): number {
    return this.polling ? 1 : 0;
  }

  get current(): number | null {
    return this.value?.celsius ?? null;
  }

  async start(): Promise<void> {
    this.stopped = false;
    await this.opts.bus.subscribe(topics.deviceSet("thermometer"), () =>
      this.opts.logger.warn("the weather thermometer cannot be set; ignored"),
    );
    this.pollTimer = this.opts.clock.interval(this.opts.pollMs, () => void this.poll());
    this.publishTimer = this.opts.clock.interval(this.opts.periodMs ?? 1000, () => this.publish());
    // Not awaited: a slow weather API must not hold up the boot; readings start when it answers.
    void this.poll();
  }

  stop(): void {
    this.stopped = true;
    this.pollTimer?.cancel();
    this.publishTimer?.cancel();
    this.pollTimer = this.publishTimer = null;
    this.controller?.abort();
  }

  /** Ask the API once (or join the question in flight); resolves when it answered or failed, never rejects. */
  poll(): Promise<void> {
    if (this.stopped) return Promise.resolve();
    this.polling ??= this.ask().finally(() => {
      this.polling = null;
    });
    return this.polling;
  }

  private async ask(): Promise<void> {
    const controller = new AbortController();
    this.controller = controller;
    const timer = this.opts.clock.timeout(this.opts.timeoutMs ?? 10_000, () => controller.abort());
    const url = openMeteoUrl(this.opts.url, this.opts.latitude, this.opts.longitude);
    let result;
    try {
      const res = await this.http.get<string>(url, { signal: controller.signal });
      result = parseOpenMeteo(res.status, String(res.data ?? ""));
    } catch (err) {
      result = {
        ok: false as const,
        error: axios.isCancel(err)
          ? "no answer in time"
          : ((err as { code?: string }).code ?? "request failed"),
      };
    } finally {
      timer.cancel();
      this.controller = null;
    }
    if (this.stopped) return;
    if (result.ok) {
      if (this.lastError) this.opts.logger.info("weather API answers again");
      this.lastError = null;
      this.value = { celsius: result.value.celsius, at: this.opts.clock.now() };
      this.publish();
    } else if (result.error !== this.lastError) {
      this.lastError = result.error;
      this.opts.logger.warn({ error: result.error }, "weather API failed; keeping the last temperature");
    }
  }

  private publish(): void {
    const v = this.value;
    const now = this.opts.clock.now();
    if (!v || now - v.at > (this.opts.maxAgeMs ?? 3 * this.opts.pollMs)) return;
    const reading: ThermometerReading = { origin: "thermometer", value: v.celsius, ts: Math.round(now) };
    this.opts.bus.send(topics.sensor("thermometer"), reading, { retain: true, qos: SENSOR_QOS });
  }
}

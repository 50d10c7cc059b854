import type { Clock, Timer } from "../../../shared/clock.js";
import type { Logger } from "../../../shared/logger.js";
import type { HueLampStatus } from "../../../shared/messages.js";
import { topics } from "../../../shared/topics.js";
import { addressedTo } from "../../fleet/addressedTo.js";
import type { MqttBus } from "../../mqtt/MqttBus.js";
import { HUE_ERROR, HueLightSchema, type HueError, type HueLightStateBody } from "./hueApi.js";
import type { HueCall, HueRestClient } from "./HueRestClient.js";
import { describeHueError } from "./parseHueResponse.js";

export interface HueLampAdapterOptions {
  bus: Pick<MqttBus, "subscribe" | "send">;
  client: HueRestClient;
  light: string;
  /** bri sent with every "on", 1-254 */
  brightness: number;
  clock: Clock;
  logger: Logger;
  /** clock ms between two commands to the light: Hue takes about 10 per second per light */
  minIntervalMs?: number;
  /** the first retry delay after a failure, doubled per failure up to maxRetryMs */
  retryMs?: number;
  maxRetryMs?: number;
  /** consecutive failed attempts before the lamp is reported unreachable */
  unreachableAfter?: number;
  /**
   * The robot whose blinker drives this light (a fleet; `defaultRobot` is ROBOT_ID): it listens on that
   * robot's `topics.robotCtrl(robot, defaultRobot, "hueLamp")` only and ignores ctrl there naming another
   * robot. Unset: every ctrlEvent(hueLamp) on the 2018 topic `ddr/ctrl/hueLamp` drives it.
   */
  follows?: { robot: string; defaultRobot: string };
  /** the light is `follows.robot`'s own (HUE_LIGHTS), so its status names that robot; else the house's lamp */
  ownLamp?: boolean;
}

/**
 * ctrlEvent(hueLamp, on|off) → the Hue bridge's REST API. The lamp is a side show: nothing here ever waits
 * on the bridge or reports back to the cleaner, so a lamp that is slow, wrong or gone cannot hold up or stop
 * cleaning; it is reported on `ddr/devices/hueLamp/status` and in the log instead.
 *
 * One command at a time, at most one per `minIntervalMs`, coalesced: only the latest wanted state is kept,
 * so a burst of blinks becomes at most one pending command. 429, 5xx, timeouts and a bridge that is down are
 * retried with exponential backoff, always with the latest wanted state, so the lamp recovers by itself.
 */
export class HueLampAdapter {
  /** the latest wanted state not yet confirmed by the bridge */
  private pending: boolean | null = null;
  private inFlight: boolean | null = null;
  private nextAllowedAt = 0;
  private waitTimer: Timer | null = null;
  private failures = 0;
  /** off after Hue error 7 on bri: the bridge (or this light) will not take our brightness */
  private sendBrightness = true;
  /** one "on" without bri after Hue error 201 (the bridge judged bri before on) */
  private plainOnNext = false;
  private stopped = true;
  private status: HueLampStatus = { reachable: true, on: null, error: null, ts: 0 };
  private lastPublished = "";

  constructor(private readonly opts: HueLampAdapterOptions) {}

  get current(): HueLampStatus {
    return { ...this.status };
  }

  async start(): Promise<void> {
    this.stopped = false;
    const { follows } = this.opts;
    const topic = follows
      ? topics.robotCtrl(follows.robot, follows.defaultRobot, "hueLamp")
      : topics.ctrl("hueLamp");
    await this.opts.bus.subscribe(topic, (msg) => {
      if (follows && !addressedTo(msg.robot, follows.robot)) return;
      if (msg.target === "hueLamp") this.command(msg.payload === "on");
    });
    // Learn the lamp's state and surface a wrong user or light at boot, not at the first START.
    void this.opts.client.getLight(this.opts.light).then((r) => this.probed(r));
  }

  stop(): void {
    this.stopped = true;
    this.waitTimer?.cancel();
    this.waitTimer = null;
    this.opts.client.abortAll();
  }

  /** Want the lamp on or off; returns at once, the bridge is told when the rate limit allows. */
  command(on: boolean): void {
    if (this.stopped) return;
    this.pending = on;
    this.pump();
  }

  private pump(): void {
    if (this.stopped || this.inFlight !== null || this.waitTimer || this.pending === null) return;
    const wait = this.nextAllowedAt - this.opts.clock.now();
    if (wait > 0) {
      this.waitTimer = this.opts.clock.timeout(wait, () => {
        this.waitTimer = null;
        this.pump();
      });
      return;
    }
    const on = this.pending;
    this.pending = null;
    this.inFlight = on;
    this.nextAllowedAt = this.opts.clock.now() + (this.opts.minIntervalMs ?? 100);
    const body: HueLightStateBody = on
      ? this.sendBrightness && !this.plainOnNext
        ? { on: true, bri: this.opts.brightness }
        : { on: true }
      : { on: false };
    if (on) this.plainOnNext = false;
    void this.opts.client.setLightState(this.opts.light, body).then((r) => this.settled(on, body, r));
  }

  private settled(on: boolean, body: HueLightStateBody, r: HueCall): void {
    this.inFlight = null;
    if (this.stopped || r.kind === "aborted") return;
    switch (r.kind) {
      case "results":
        this.judge(on, body, r.successes, r.errors);
        break;
      case "timeout":
        this.failed(on, "the bridge did not answer in time", true);
        break;
      case "network":
        this.failed(on, `cannot reach the bridge (${r.reason})`, true);
        break;
      case "http": {
        const why =
          r.status === 429
            ? "the bridge asks to slow down (HTTP 429)"
            : `the bridge answered HTTP ${r.status}`;
        this.failed(on, why, r.status === 429 || r.status >= 500, r.retryAfterMs);
        break;
      }
      case "resource":
        this.failed(on, "the bridge answered a command with an object, not a result list", false);
        break;
      case "bad":
        this.failed(on, `the bridge's answer is not Hue v1 (${r.reason})`, false);
        break;
    }
    this.pump();
  }

  /** Hue judges each parameter on its own: `on` may succeed while `bri` fails (7, 201). */
  private judge(
    on: boolean,
    body: HueLightStateBody,
    successes: Map<string, unknown>,
    errors: HueError[],
  ): void {
    const onBri = (e: HueError) => e.address.endsWith("/state/bri");
    for (const e of errors) {
      if (e.type === HUE_ERROR.invalidValue && onBri(e) && this.sendBrightness) {
        this.sendBrightness = false;
        this.opts.logger.warn(
          { error: e.description },
          "the bridge refuses our brightness; sending on/off only",
        );
      }
      if (e.type === HUE_ERROR.deviceIsOff && onBri(e)) this.plainOnNext = true;
    }
    const confirmed = successes.get(`/lights/${this.opts.light}/state/on`);
    if (typeof confirmed === "boolean") {
      // The lamp did what was asked; an error on bri alone is a detail, not a failure.
      this.succeeded(confirmed);
      if (this.pending === confirmed) this.pending = null;
      return;
    }
    const briOnly =
      body.bri !== undefined &&
      errors.length > 0 &&
      errors.every(
        (e) => onBri(e) && (e.type === HUE_ERROR.invalidValue || e.type === HUE_ERROR.deviceIsOff),
      );
    // 7 or 201 on bri and nothing about on: the next attempt (at the next rate slot) sends on alone.
    if (briOnly) {
      if (this.pending === null) this.pending = on;
      return;
    }
    const first = errors[0];
    this.failed(on, first ? describeHueError(first, this.opts.light) : "the bridge confirmed nothing", false);
  }

  private succeeded(on: boolean): void {
    if (!this.status.reachable) this.opts.logger.info({ light: this.opts.light }, "Hue lamp reachable again");
    this.failures = 0;
    this.setStatus({ reachable: true, on, error: null });
  }

  /**
   * Keep the latest wanted state (the failed one unless a newer command came) and try again after a backoff.
   * `transport` failures (no answer, 429, 5xx) count towards "unreachable"; a bridge that answers with a Hue
   * error is reachable but wrong, which retrying slowly keeps visible without flooding it.
   */
  private failed(on: boolean, error: string, transport: boolean, retryAfterMs: number | null = null): void {
    this.failures++;
    if (this.pending === null) this.pending = on;
    const backoff = Math.min(
      (this.opts.retryMs ?? 250) * 2 ** (this.failures - 1),
      this.opts.maxRetryMs ?? 5000,
    );
    this.nextAllowedAt = this.opts.clock.now() + Math.max(backoff, retryAfterMs ?? 0);
    const unreachable = transport && this.failures >= (this.opts.unreachableAfter ?? 3);
    if (unreachable && this.status.reachable)
      this.opts.logger.warn(
        { light: this.opts.light, error },
        "Hue lamp unreachable; cleaning goes on without it",
      );
    else if (error !== this.status.error)
      this.opts.logger.warn({ light: this.opts.light, error }, "Hue lamp command failed");
    // A bridge that answers, even with a Hue error, is reachable.
    this.setStatus({ reachable: transport ? this.status.reachable && !unreachable : true, error });
  }

  private probed(r: HueCall): void {
    if (this.stopped) return;
    if (r.kind === "resource") {
      const light = HueLightSchema.safeParse(r.value);
      if (!light.success) return this.setStatus({ error: "the bridge's light is not a Hue v1 light" });
      const error =
        light.data.state.reachable === false ? `the bridge cannot reach light ${this.opts.light}` : null;
      if (error) this.opts.logger.warn({ light: this.opts.light }, error);
      // A command already confirmed knows better than this (older) answer.
      return this.setStatus({ on: this.status.on ?? light.data.state.on, error });
    }
    if (r.kind === "results" && r.errors[0]) {
      const error = describeHueError(r.errors[0], this.opts.light);
      this.opts.logger.warn({ light: this.opts.light, error }, "Hue lamp not usable");
      return this.setStatus({ error });
    }
    if (r.kind === "network" || r.kind === "timeout") {
      this.opts.logger.warn({ light: this.opts.light, kind: r.kind }, "Hue bridge not reachable yet");
      this.setStatus({ error: "cannot reach the bridge yet" });
    }
  }

  private setStatus(patch: Partial<Omit<HueLampStatus, "ts">>): void {
    this.status = { ...this.status, ...patch, ts: Math.round(this.opts.clock.now()) };
    const key = JSON.stringify({ ...this.status, ts: 0 });
    if (key === this.lastPublished) return;
    this.lastPublished = key;
    const robot = this.opts.ownLamp ? this.opts.follows?.robot : undefined;
    this.opts.bus.send(topics.hueLampStatus(), robot ? { ...this.status, robot } : this.status, {
      retain: true,
    });
  }
}

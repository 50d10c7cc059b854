import type { Topic } from "../../shared/topicTable.js";
import type { Clock, Timer } from "../../shared/clock.js";
import type { Logger } from "../../shared/logger.js";
import type { Ctrl } from "../../shared/messages.js";
import { topics } from "../../shared/topics.js";
import { addressedTo } from "../fleet/addressedTo.js";
import type { MqttBus } from "../mqtt/MqttBus.js";

export interface BlinkerOptions {
  bus: MqttBus;
  clock: Clock;
  logger: Logger;
  blinkMs: number;
  /** whose runtime settings (ddr/{robot}/settings) may change blinkMs */
  robotId?: string;
  /** hueLamp for the virtual robot (R-BlinkHue), robotLed for a physical one (R-BlinkLed) */
  lamp: "hueLamp" | "robotLed";
  /**
   * With robotId: the deployment's default robot (ROBOT_ID; unset: robotId itself). The default robot's
   * blinker keeps the 2018 topics `ddr/ctrl/blinker|{lamp}`, any other's uses `ddr/{robotId}/ctrl/…`
   * (shared/topics.ts `robotCtrl`). Its lamp events name robotId.
   */
  defaultRobot?: string;
}

/**
 * The blinker actor of 2018 as its own component: ctrlMsg(blinker, on) starts ctrlEvent(lamp, on|off)
 * alternating every blinkMs; ctrlMsg(blinker, off) stops it and leaves the lamp off.
 */
export class Blinker {
  private timer: Timer | null = null;
  private lit = false;
  private blinkMs: number;

  constructor(private readonly opts: BlinkerOptions) {
    this.blinkMs = opts.blinkMs;
  }

  async start(): Promise<void> {
    await this.opts.bus.subscribe(this.ctrlTopic("blinker"), (msg) => {
      if (msg.target !== "blinker") return;
      const { robotId } = this.opts;
      if (robotId && !addressedTo(msg.robot, robotId)) return;
      if (msg.payload === "on") this.on();
      else this.off();
    });
    if (this.opts.robotId)
      await this.opts.bus.subscribe(topics.settings(this.opts.robotId), (settings) => {
        this.blinkMs = settings.blinkMs; // from the next ctrlMsg(blinker, on)
      });
    this.emit("off");
  }

  stop(): void {
    this.timer?.cancel();
    this.timer = null;
  }

  get blinking(): boolean {
    return this.timer !== null;
  }

  private on(): void {
    if (this.timer) return;
    this.opts.logger.info({ lamp: this.opts.lamp }, "blinking");
    this.emit("on");
    this.timer = this.opts.clock.interval(this.blinkMs, () => this.emit(this.lit ? "off" : "on"));
  }

  private off(): void {
    this.timer?.cancel();
    this.timer = null;
    this.emit("off");
  }

  private emit(payload: "on" | "off"): void {
    this.lit = payload === "on";
    const { robotId } = this.opts;
    const msg: Ctrl = { target: this.opts.lamp, payload, ...(robotId ? { robot: robotId } : {}) };
    this.opts.bus.send(this.ctrlTopic(this.opts.lamp), msg);
  }

  /** without robotId the one blinker of 2018, on the house-wide names */
  private ctrlTopic(target: "blinker" | "hueLamp" | "robotLed"): Topic<"ctrl" | "robotCtrl"> {
    const { robotId, defaultRobot } = this.opts;
    return robotId ? topics.robotCtrl(robotId, defaultRobot ?? robotId, target) : topics.ctrl(target);
  }
}

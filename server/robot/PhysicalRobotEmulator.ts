import type { Clock, Timer } from "../../shared/clock.js";
import type { Logger } from "../../shared/logger.js";
import type { RobotEvent } from "../../shared/messages.js";
import { topics } from "../../shared/topics.js";
import { addressedTo } from "../fleet/addressedTo.js";
import type { MqttBus } from "../mqtt/MqttBus.js";
import type { InFlightCounter } from "../InFlightCounter.js";
import { VirtualRobotAdapter } from "./VirtualRobotAdapter.js";

export interface PhysicalRobotEmulatorOptions {
  robotId: string;
  /**
   * The deployment's default robot (ROBOT_ID; unset: robotId). The default robot's LED listens on
   * `ddr/ctrl/robotLed` and its room's sonars report on `ddr/sensors/sonarN`; any other robot's on
   * `ddr/{robotId}/ctrl/robotLed` and `ddr/{robotId}/sensors/sonarN` (shared/topics.ts).
   */
  defaultRobot?: string;
  /** the simulated room standing in for the real one */
  simHost: string;
  simPort: number;
  /** the robot's own MQTT connection (give it a will: docs/physical-robot.md §2) */
  bus: MqttBus;
  clock: Clock;
  logger: Logger;
  /** clock ms between two "connected" announcements, so a cleaner that starts later learns the robot is there */
  announceMs?: number;
  /** told at every LED change */
  onLed?: (on: boolean, at: number) => void;
  /** counts the frames to and from the sim (see InFlightCounter), when it runs in a system's process */
  inFlight?: InFlightCounter;
}

export interface LedChange {
  at: number;
  on: boolean;
}

/**
 * How many LED changes `ledHistory` keeps, newest last. The emulator runs for days as its own process, and a
 * blinking LED changes twice a second while cleaning: kept whole, the history grew for ever.
 */
export const LED_HISTORY_SIZE = 1000;

/**
 * A physical robot as docs/physical-robot.md specifies it, emulated on top of the sim: what an mBot's firmware
 * or a ROS bridge would do. Its body (wheels, bumper, the room's sonars) is the sim over the 2018 TCP protocol,
 * through the same translation the virtual adapter makes; what makes it a *physical* robot is that it speaks
 * the MQTT contract itself, in its own process if wanted (`npm run robot:emulate`): it takes `ddr/{robot}/move`,
 * answers on `ddr/{robot}/event`, announces itself, and has an LED driven by ctrlEvent(robotLed, on|off),
 * which it records so tests and people can see it blink.
 */
export class PhysicalRobotEmulator {
  private readonly body: VirtualRobotAdapter;
  private announcer: Timer | null = null;
  private ledOn: boolean | null = null;
  /** the latest LED changes, oldest first (at most LED_HISTORY_SIZE) */
  readonly ledHistory: LedChange[] = [];
  private changes = 0;

  /** every LED change since the emulator started (the history keeps only the last LED_HISTORY_SIZE) */
  get ledChanges(): number {
    return this.changes;
  }

  constructor(private readonly opts: PhysicalRobotEmulatorOptions) {
    this.body = new VirtualRobotAdapter({
      robotId: opts.robotId,
      ...(opts.defaultRobot ? { defaultRobot: opts.defaultRobot } : {}),
      host: opts.simHost,
      port: opts.simPort,
      bus: opts.bus,
      clock: opts.clock,
      logger: opts.logger.child({ part: "body" }),
      ...(opts.inFlight ? { inFlight: opts.inFlight } : {}),
    });
  }

  /** the LED now: null until the first ctrlEvent(robotLed) */
  get led(): boolean | null {
    return this.ledOn;
  }

  get connected(): boolean {
    return this.body.connected;
  }

  async start(): Promise<void> {
    const { robotId, defaultRobot } = this.opts;
    await this.opts.bus.subscribe(topics.robotCtrl(robotId, defaultRobot ?? robotId, "robotLed"), (msg) => {
      if (msg.target === "robotLed" && addressedTo(msg.robot, robotId)) this.setLed(msg.payload === "on");
    });
    await this.body.start();
    this.announcer = this.opts.clock.interval(this.opts.announceMs ?? 2000, () => {
      if (this.body.connected) this.emit({ type: "connection", connected: true });
    });
  }

  async stop(): Promise<void> {
    this.announcer?.cancel();
    this.announcer = null;
    const wasConnected = this.body.connected;
    await this.body.stop();
    // Say goodbye before the connection closes; the MQTT will covers the cases where this never runs.
    if (wasConnected) await this.publishQuietly({ type: "connection", connected: false });
  }

  private setLed(on: boolean): void {
    if (on === this.ledOn) return;
    this.ledOn = on;
    const at = this.opts.clock.now();
    this.changes++;
    this.ledHistory.push({ at, on });
    if (this.ledHistory.length > LED_HISTORY_SIZE)
      this.ledHistory.splice(0, this.ledHistory.length - LED_HISTORY_SIZE);
    this.opts.logger.debug({ on }, "LED");
    this.opts.onLed?.(on, at);
  }

  private emit(event: RobotEvent): void {
    this.opts.bus.send(topics.event(this.opts.robotId), event);
  }

  private async publishQuietly(event: RobotEvent): Promise<void> {
    try {
      await this.opts.bus.publish(topics.event(this.opts.robotId), event);
    } catch (err) {
      this.opts.logger.warn({ err: (err as Error).message }, "could not say goodbye");
    }
  }
}

import type { Clock } from "../../shared/clock.js";
import type { Logger } from "../../shared/logger.js";
import type { HaState } from "../../shared/messages.js";
import type { RobotState } from "../../shared/state.js";
import { topicFilter } from "../../shared/topicTable.js";
import { topics } from "../../shared/topics.js";
import type { RobotDirectory } from "../console/RobotDirectory.js";
import { sendCommand } from "../console/sendCommand.js";
import type { MqttBus } from "../mqtt/MqttBus.js";
import {
  discoveryConfig,
  discoveryTopic,
  HA_ENTITIES,
  haVacuumState,
  lastRunOf,
  robotOfNode,
} from "./haDiscovery.js";

/** The user HA's commands run as: the cleaner's refusals, the history and the event log name it. */
export const HA_USER = "home-assistant";

export interface HomeAssistantBridgeOptions {
  /** the console's connection: it may publish the commands, HA's state and the discovery configs */
  bus: MqttBus;
  directory: RobotDirectory;
  /** the fleet: every robot gets its entities; others' retained configs are removed */
  robots: readonly string[];
  prefix: string;
  version: string;
  /** the console's wall clock: the commands' stamp and the wait for their answers */
  wallClock: Clock;
  replyTimeoutMs: number;
  logger: Logger;
}

/**
 * Home Assistant's MQTT discovery for every robot (HA_DISCOVERY=true): one vacuum entity (state schema,
 * START and STOP only) and sensors for progress, temperature, the last run and the lamp, grouped by a
 * device block, available while the robot's cleaner is. It publishes the configs retained (again when HA
 * says it is back on `<prefix>/status`), keeps `ddr/{robot}/ha/state` retained in step with the robot's
 * state, and turns HA's commands on `ddr/{robot}/ha/cmd` into START/STOP from user `home-assistant`, so
 * the same refusals, history and event log apply. Configs of robots no longer in the fleet are emptied,
 * which removes their entities from HA.
 */
export class HomeAssistantBridge {
  private unsubscribe: (() => void) | null = null;
  private readonly lastRun = new Map<string, string | null>();
  private readonly sent = new Map<string, string>();

  constructor(private readonly opts: HomeAssistantBridgeOptions) {}

  async start(): Promise<void> {
    const { bus, prefix, robots } = this.opts;
    await bus.subscribeRaw(`${prefix}/+/+/+/config`, (topic, payload) => {
      const robot = robotOfNode(topic.split("/")[2] ?? "");
      if (robot !== null && !robots.includes(robot) && payload.length > 0) this.removeConfig(topic);
    });
    // HA's birth message: after HA restarts it has forgotten what is not retained, so say it all again
    await bus.subscribeRaw(`${prefix}/status`, (_topic, payload) => {
      if (payload.toString("utf8") === "online") this.announce();
    });
    await bus.subscribe(topicFilter("haCmd"), (msg, topic) => this.command(topic.split("/")[1], msg.cmd));
    this.announce();
    this.unsubscribe = this.opts.directory.onState((state) => this.publishState(state));
    for (const state of this.opts.directory.list()) this.publishState(state);
  }

  stop(): void {
    this.unsubscribe?.();
    this.unsubscribe = null;
  }

  private announce(): void {
    for (const robot of this.opts.robots)
      for (const entity of HA_ENTITIES)
        this.send(
          discoveryTopic(this.opts.prefix, robot, entity),
          JSON.stringify(discoveryConfig(robot, entity, this.opts.version)),
        );
  }

  private removeConfig(topic: string): void {
    this.opts.logger.info({ topic }, "removing the Home Assistant entity of a robot no longer in the fleet");
    this.send(topic, "");
  }

  private publishState(state: RobotState): void {
    if (!this.opts.robots.includes(state.robot)) return;
    const finished = lastRunOf(state);
    if (finished !== null || !this.lastRun.has(state.robot)) this.lastRun.set(state.robot, finished);
    const ha: HaState = {
      state: haVacuumState(state),
      progress: Math.round(state.progress * 100),
      temperature: state.conditions.temperature,
      last_run: this.lastRun.get(state.robot) ?? null,
      lamp: state.lamp === "on" ? "ON" : "OFF",
    };
    const topic = topics.haState(state.robot);
    const payload = JSON.stringify(ha);
    if (this.sent.get(topic) === payload) return; // the state stream repeats itself far more than HA needs
    this.sent.set(topic, payload);
    this.opts.bus
      .publish(topic, ha, { retain: true })
      .catch((err: unknown) =>
        this.opts.logger.warn({ err: (err as Error).message, topic }, "Home Assistant publish failed"),
      );
  }

  /** The same path as the console's buttons (sendCommand): stamped, sent only now, withdrawn after the wait. */
  private command(robot: string | undefined, cmd: "start" | "stop"): void {
    if (robot === undefined || !this.opts.robots.includes(robot)) return;
    sendCommand(this.opts, topics.cmd(robot), { cmd, user: HA_USER }, this.opts.replyTimeoutMs)
      .then((answer) => {
        if (!answer) this.opts.logger.warn({ robot, cmd }, "Home Assistant's command got no answer");
        else if (!answer.ok)
          this.opts.logger.info({ robot, cmd, reason: answer.reason }, "Home Assistant's command refused");
      })
      .catch((err: unknown) => this.opts.logger.warn({ err: (err as Error).message }, "HA command failed"));
  }

  private send(topic: string, payload: string): void {
    this.opts.bus
      .publishRaw(topic, payload, { retain: true })
      .catch((err: unknown) =>
        this.opts.logger.warn({ err: (err as Error).message, topic }, "Home Assistant publish failed"),
      );
  }
}

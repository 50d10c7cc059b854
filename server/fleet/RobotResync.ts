import type { Logger } from "../../shared/logger.js";
import { PresenceSchema, SonarReadingSchema, type SonarReading } from "../../shared/messages.js";
import { topics } from "../../shared/topics.js";
import type { MqttBus } from "../mqtt/MqttBus.js";

export interface RobotResyncOptions {
  robotId: string;
  /** the robot adapter's connection (VirtualRobotAdapter's), which publishes the robot's events */
  bus: Pick<MqttBus, "subscribe" | "send">;
  /** whether the adapter has the robot (the sim said webpage-ready) */
  linkUp: () => boolean;
  /** true for the deployment's default robot: sonar readings naming no robot are its own */
  ownsUnaddressed: boolean;
  logger: Logger;
}

/**
 * The robot side's answer to a cleaner that (re)appears: the cleaner learns that the robot is connected
 * only from a `connection` event and where it stands from sonar readings, and neither is retained for it
 * alone (events are not retained; in a fleet every robot's sonars share `ddr/sensors/sonarN`, so the
 * broker keeps only the last robot's). A cleaner started after the robot, or restarted, would never hear
 * them; so when its presence says `online: true`, this repeats the link state and this robot's latest
 * sonar readings. Harmless when nothing was missed: the cleaner records the same values again.
 */
export class RobotResync {
  private readonly latest = new Map<"sonar1" | "sonar2", SonarReading>();

  constructor(private readonly opts: RobotResyncOptions) {}

  async start(): Promise<void> {
    const { bus, robotId } = this.opts;
    for (const sonar of ["sonar1", "sonar2"] as const)
      await bus.subscribe(topics.sensor(sonar), SonarReadingSchema, (reading) => {
        const mine = reading.robot === undefined ? this.opts.ownsUnaddressed : reading.robot === robotId;
        if (mine) this.latest.set(reading.origin, reading);
      });
    await bus.subscribe(topics.presence(robotId, "cleaner"), PresenceSchema, (presence) => {
      if (presence.online) this.repeat();
    });
  }

  private repeat(): void {
    const { bus, robotId } = this.opts;
    if (this.opts.linkUp()) bus.send(topics.event(robotId), { type: "connection", connected: true });
    for (const reading of this.latest.values())
      bus.send(topics.sensor(reading.origin), reading, { retain: true });
    this.opts.logger.debug({ robot: robotId, sonars: this.latest.size }, "told the cleaner what it missed");
  }
}

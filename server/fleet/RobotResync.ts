import type { Topic } from "../../shared/topicTable.js";
import type { Logger } from "../../shared/logger.js";
import type { SonarReading } from "../../shared/messages.js";
import { SONAR_NAMES, topics, type SonarName } from "../../shared/topics.js";
import type { MqttBus } from "../mqtt/MqttBus.js";
import { addressedTo } from "./addressedTo.js";

export interface RobotResyncOptions {
  robotId: string;
  /** the deployment's default robot (ROBOT_ID): its sonars are on the 2018 names (shared/topics.ts `roomSonar`) */
  defaultRobot: string;
  /** the robot adapter's connection (VirtualRobotAdapter's), which publishes the robot's events */
  bus: Pick<MqttBus, "subscribe" | "send">;
  /** whether the adapter has the robot (the sim said webpage-ready) */
  linkUp: () => boolean;
  logger: Logger;
}

/**
 * The robot side's answer to a cleaner that (re)appears: the cleaner learns that the robot is connected
 * only from a `connection` event and where it stands from sonar readings. Events are not retained; sonar
 * readings are, but the default robot's topic `ddr/sensors/sonarN` is shared with any 2018 sonar in the
 * room, and a broker restarted without persistence has lost them all. A cleaner started after the robot, or
 * restarted, would hear neither; so when its presence says `online: true`, this repeats the link state and
 * this robot's latest sonar readings. Harmless when nothing was missed: the cleaner records the same values.
 */
export class RobotResync {
  private readonly latest = new Map<SonarName, SonarReading>();

  constructor(private readonly opts: RobotResyncOptions) {}

  async start(): Promise<void> {
    const { bus, robotId } = this.opts;
    for (const sonar of SONAR_NAMES)
      await bus.subscribe(this.sonarTopic(sonar), (reading) => {
        if (addressedTo(reading.robot, robotId)) this.latest.set(reading.origin, reading);
      });
    await bus.subscribe(topics.presence(robotId, "cleaner"), (presence) => {
      if (presence.online) this.repeat();
    });
  }

  private repeat(): void {
    const { bus, robotId } = this.opts;
    if (this.opts.linkUp()) bus.send(topics.event(robotId), { type: "connection", connected: true });
    for (const reading of this.latest.values())
      bus.send(this.sonarTopic(reading.origin), reading, { retain: true });
    this.opts.logger.debug({ robot: robotId, sonars: this.latest.size }, "told the cleaner what it missed");
  }

  private sonarTopic(name: SonarName): Topic<"sonar" | "robotSonar"> {
    return topics.roomSonar(this.opts.robotId, this.opts.defaultRobot, name);
  }
}

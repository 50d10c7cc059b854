import type { Topic } from "../../shared/topicTable.js";
import type { Clock } from "../../shared/clock.js";
import type { Presence as PresencePayload } from "../../shared/messages.js";
import { topics, type HouseComponent, type RobotComponent } from "../../shared/topics.js";
import type { MqttBus, MqttBusOptions } from "../mqtt/MqttBus.js";

/**
 * One component's presence on MQTT: a retained last will saying `online: false`, given to its connection
 * (the broker publishes it when the connection dies unannounced), a retained `online: true` once the
 * component has started (and after every reconnect, see MqttBus.announce), and `online: false` when it
 * stops cleanly (a clean disconnect never triggers the will: MQTT 3.1.1 §3.1.2.5).
 */
export class Presence {
  private constructor(
    readonly component: RobotComponent | HouseComponent,
    readonly topic: Topic<"presence" | "housePresence">,
    private readonly clock: Clock,
  ) {}

  /** `ddr/{robot}/presence/{component}` */
  static ofRobot(robot: string, component: RobotComponent, clock: Clock): Presence {
    return new Presence(component, topics.presence(robot, component), clock);
  }

  /** `ddr/presence/{component}`: the console and the devices are the house's, not a robot's */
  static ofHouse(component: HouseComponent, clock: Clock): Presence {
    return new Presence(component, topics.housePresence(component), clock);
  }

  /** the will for the component's connection; its `at` is the time of connecting */
  will(): NonNullable<MqttBusOptions["will"]> {
    return { topic: this.topic, payload: JSON.stringify(this.payload(false)), retain: true };
  }

  /** Say `online: true` (retained), now and after every reconnect. Call once the component has started. */
  online(bus: Pick<MqttBus, "announce">): Promise<void> {
    return bus.announce(this.topic, () => this.payload(true));
  }

  /** Say `online: false` (retained) before a clean stop; nothing when the link is already down. */
  offline(bus: Pick<MqttBus, "connected" | "send">): void {
    if (bus.connected) bus.send(this.topic, this.payload(false), { retain: true });
  }

  private payload(online: boolean): PresencePayload {
    return { component: this.component, online, at: Math.max(0, Math.round(this.clock.now())) };
  }
}

import type { Scene } from "../shared/scene.js";
import type { SimSnapshot } from "../shared/state.js";
import type { Topic, TopicInput, TopicName } from "../shared/topicTable.js";
import { topics } from "../shared/topics.js";

/** The part of an MQTT connection the viewer stream needs (server/mqtt/MqttBus fits). */
export interface Publisher {
  send<K extends TopicName>(
    topic: Topic<K>,
    payload: TopicInput<K>,
    opts?: { retain?: boolean; qos?: 0 | 1 },
  ): void;
}

/**
 * The viewer stream: the scene once (retained, for drawing the room) and every snapshot the runner emits
 * (retained too, so a page that opens mid-run sees the robot at once). Snapshots are QoS 0: a lost frame is
 * replaced by the next one 50 ms later.
 */
export class SimViewerPublisher {
  constructor(
    private readonly robotId: string,
    private scene: Scene,
    private readonly bus: Publisher,
  ) {}

  /** The room changed (a room switch): publish the new scene, retained, for every viewer to redraw. */
  publishNewScene(scene: Scene): void {
    this.scene = scene;
    this.publishScene();
  }

  publishScene(): void {
    this.bus.send(topics.scene(this.robotId), this.scene, { retain: true });
  }

  publishSnapshot(snapshot: SimSnapshot): void {
    this.bus.send(topics.sim(this.robotId), snapshot, { retain: true, qos: 0 });
  }
}

import mqtt, { type MqttClient } from "mqtt";
import {
  HueLampStatusSchema,
  LogEntrySchema,
  PresenceSchema,
  type HueLampStatus,
  type LogEntry,
  type Presence,
} from "../../../shared/messages.js";
import { parseScene, type Scene } from "../../../shared/scene.js";
import {
  RobotStateSchema,
  SimSnapshotSchema,
  type RobotState,
  type SimSnapshot,
} from "../../../shared/state.js";
import { ROBOT_ID_RE, topics } from "../../../shared/topics.js";
import { parseWith, type Parsed } from "../../../shared/validation.js";

export interface LiveHandlers {
  onState(state: RobotState): void;
  onScene(scene: Scene): void;
  onSnapshot(snapshot: SimSnapshot): void;
  /** one new line of the robot's event log */
  onLog(entry: LogEntry): void;
  /** what the Hue bridge says about the lamp (the lamp the blinker drives) */
  onHueStatus(status: HueLampStatus): void;
  /** true when the broker link is up, false when it dropped (mqtt.js keeps retrying) */
  onConnection(up: boolean): void;
  /** any robot's component said it is online or offline (retained, or its last will) */
  onPresence(robot: string, presence: Presence): void;
}

/** Every robot's presence: the dashboard shows the watched robot's and learns of robots it had not seen. */
const PRESENCE_FILTER = "ddr/+/presence/+";

/** `ws://host/mqtt`, or `wss://` when the page came over https. */
export function liveUrl(location: Location): string {
  return `${location.protocol === "https:" ? "wss:" : "ws:"}//${location.host}/mqtt`;
}

/**
 * The browser's read-only MQTT link (ARCHITECTURE.md §7): it subscribes to the robot's state, event log,
 * scene and sim topics and the Hue lamp's status, and never publishes. The broker authenticates the WebSocket by the session cookie, so no username
 * is sent. Every payload is validated against the shared schemas; a bad one is dropped and counted.
 */
export class LiveLink {
  private client: MqttClient | null = null;
  private droppedCount = 0;
  private staleCount = 0;
  /** the topics a message came on since the link last (re)connected (see `receive`) */
  private readonly heard = new Set<string>();
  private readonly decoder = new TextDecoder();

  constructor(
    private readonly url: string,
    private readonly robot: string,
    private readonly handlers: LiveHandlers,
  ) {}

  get dropped(): number {
    return this.droppedCount;
  }

  /** retained copies left out because a newer message had come on their topic (see `receive`) */
  get staleRetained(): number {
    return this.staleCount;
  }

  start(): void {
    if (this.client) return;
    const client = mqtt.connect(this.url, {
      protocolVersion: 4,
      clean: true,
      clientId: `ddr-web-${Math.random().toString(36).slice(2, 10)}`,
      reconnectPeriod: 2000,
      connectTimeout: 8000,
      keepalive: 30,
    });
    const wanted = [
      topics.state(this.robot),
      topics.log(this.robot),
      topics.scene(this.robot),
      topics.sim(this.robot),
      topics.hueLampStatus(),
      PRESENCE_FILTER,
    ];
    // After stop() the old client may still emit a last "close": `current` keeps it from reaching the page.
    const current = () => this.client === client;
    const down = () => {
      if (current()) this.handlers.onConnection(false);
    };
    client.on("connect", () => {
      if (!current()) return;
      // a new connection (clean session): what was published while it was down comes only as retained copies
      this.heard.clear();
      this.handlers.onConnection(true);
      client.subscribe(wanted, { qos: 0 });
    });
    client.on("close", down);
    client.on("offline", down);
    // mqtt.js reports connection errors here and keeps reconnecting; the banner says so already.
    client.on("error", down);
    client.on("message", (topic, payload, packet) => {
      if (current()) this.receive(topic, payload, packet.retain);
    });
    this.client = client;
  }

  stop(): void {
    const client = this.client;
    this.client = null;
    client?.end(true);
  }

  /**
   * A retained copy (`retained`: sent because we subscribed, MQTT 3.1.1 §3.3.1.3) of a topic a message
   * already came on since the link connected is older than that message, so it is left out. The broker
   * (aedes) takes a new subscription's retained messages from its store ahead of sending them and writes
   * them one after another once the SUBACK is out, each after the one before, while a message published
   * meanwhile goes straight to the page: a cleaner's last will published in that window reached the page
   * before the "cleaner online" retained before it, which then said the cleaner was back (presence.spec in
   * CI; tests/integration/liveLinkRetained.test.ts). Anything newer than a retained copy comes live on the
   * subscription, so nothing newer is left out. The server's MqttBus does the same (`dispatch`).
   */
  private receive(topic: string, payload: Uint8Array, retained: boolean): void {
    if (retained && this.heard.has(topic)) {
      this.staleCount++;
      return;
    }
    this.heard.add(topic);
    this.route(topic, payload);
  }

  private route(topic: string, payload: Uint8Array): void {
    let data: unknown;
    try {
      data = JSON.parse(this.decoder.decode(payload));
    } catch {
      this.droppedCount++;
      return;
    }
    const h = this.handlers;
    if (topic === topics.state(this.robot))
      this.deliver(parseWith(RobotStateSchema, data), (s) => h.onState(s));
    else if (topic === topics.sim(this.robot))
      this.deliver(parseWith(SimSnapshotSchema, data), (s) => h.onSnapshot(s));
    else if (topic === topics.log(this.robot))
      this.deliver(parseWith(LogEntrySchema, data), (e) => h.onLog(e));
    else if (topic === topics.hueLampStatus())
      this.deliver(parseWith(HueLampStatusSchema, data), (st) => {
        // a lamp of another robot's (HUE_LIGHTS); one naming no robot is the house's, shown for all
        if (st.robot === undefined || st.robot === this.robot) h.onHueStatus(st);
      });
    else if (presenceRobot(topic) !== null)
      this.deliver(parseWith(PresenceSchema, data), (p) => {
        const robot = presenceRobot(topic, p.component);
        if (robot === null) this.droppedCount++;
        else h.onPresence(robot, p);
      });
    else if (topic === topics.scene(this.robot)) this.deliverScene(data);
    else this.droppedCount++;
  }

  private deliver<T>(parsed: Parsed<T>, to: (value: T) => void): void {
    if (parsed.ok) to(parsed.value);
    else this.droppedCount++;
  }

  private deliverScene(data: unknown): void {
    let scene: Scene;
    try {
      scene = parseScene(data, "scene");
    } catch {
      this.droppedCount++;
      return;
    }
    this.handlers.onScene(scene);
  }
}

/** The robot of `ddr/{robot}/presence/{component}` (with that component, when given), else null. */
function presenceRobot(topic: string, component?: string): string | null {
  const levels = topic.split("/");
  const [root, robot = "", level, last] = levels;
  if (levels.length !== 4 || root !== "ddr" || level !== "presence" || !ROBOT_ID_RE.test(robot)) return null;
  return component === undefined || component === last ? robot : null;
}

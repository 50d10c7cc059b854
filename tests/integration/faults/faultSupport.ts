import type { MqttBus } from "../../../server/mqtt/MqttBus.js";
import {
  CtrlSchema,
  HueMockLightsSchema,
  LogEntrySchema,
  MoveSchema,
  PresenceSchema,
  RobotEventSchema,
  type Ctrl,
  type HueMockLights,
  type LogEntry,
  type Move,
  type RobotEvent,
} from "../../../shared/messages.js";
import { RobotStateSchema, type RobotState } from "../../../shared/state.js";
import { topics } from "../../../shared/topics.js";

/** What the fault tests watch on MQTT, in arrival order, from one extra connection (as a console is). */
export class FaultRecorder {
  readonly moves: Move[] = [];
  readonly events: RobotEvent[] = [];
  readonly states: RobotState[] = [];
  readonly logs: LogEntry[] = [];
  /** ctrlEvent(hueLamp, on|off) as the blinker sent them */
  readonly lampCtrl: Ctrl[] = [];
  /** the embedded mock Hue bridge's lights, as it last published them (what the bridge holds) */
  bridge: HueMockLights | null = null;
  /** every presence message: which component's connection said it is online (or not) */
  readonly presence: Array<{ topic: string; online: boolean }> = [];

  static async on(bus: MqttBus, robot = "ddr"): Promise<FaultRecorder> {
    const rec = new FaultRecorder();
    await bus.subscribe(topics.move(robot), MoveSchema, (m) => rec.moves.push(m));
    await bus.subscribe(topics.event(robot), RobotEventSchema, (e) => rec.events.push(e));
    await bus.subscribe(topics.state(robot), RobotStateSchema, (s) => rec.states.push(s));
    await bus.subscribe(topics.log(robot), LogEntrySchema, (l) => rec.logs.push(l));
    await bus.subscribe(topics.ctrl("hueLamp"), CtrlSchema, (c) => rec.lampCtrl.push(c));
    await bus.subscribe(topics.hueMockLights(), HueMockLightsSchema, (l) => (rec.bridge = l));
    for (const filter of ["ddr/+/presence/+", "ddr/presence/+"])
      await bus.subscribe(filter, PresenceSchema, (p, topic) =>
        rec.presence.push({ topic, online: p.online }),
      );
    return rec;
  }

  get state(): RobotState | null {
    return this.states.at(-1) ?? null;
  }

  /** whether the mock bridge's light 1 is on (null before the bridge said anything) */
  get bridgeLightOn(): boolean | null {
    return this.bridge?.lights.find((l) => l.id === "1")?.on ?? null;
  }

  /** the cleaner sees the robot connected at the start point, and both sensors */
  get ready(): boolean {
    const s = this.state;
    return (
      !!s?.robotConnected &&
      s.conditions.sonar1 !== null &&
      s.conditions.temperature !== null &&
      s.conditions.clock !== null
    );
  }

  /** the components that said `online: true` in presence messages from index `from` on */
  onlineSince(from: number): Set<string> {
    return new Set(this.presence.slice(from).flatMap((p) => (p.online ? [p.topic] : [])));
  }

  connections(): boolean[] {
    return this.events.flatMap((e) => (e.type === "connection" ? [e.connected] : []));
  }
}

import type { z } from "zod";
import {
  ClockReadingSchema,
  ClockSetSchema,
  CmdReplySchema,
  CmdSchema,
  CtrlSchema,
  HaCmdSchema,
  HaStateSchema,
  HueLampStatusSchema,
  HueLinkButtonSchema,
  HueMockLightsSchema,
  LogEntrySchema,
  MoveSchema,
  PresenceSchema,
  RobotEventSchema,
  RoomCmdSchema,
  SonarReadingSchema,
  ThermometerReadingSchema,
  ThermometerSetSchema,
} from "./messages.js";
import { SceneSchema } from "./scene.js";
import { RuntimeSettingsSchema } from "./settings.js";
import { RobotStateSchema, SimSnapshotSchema } from "./state.js";
import { CTRL_TARGETS, HOUSE_COMPONENTS, ROBOT_COMPONENTS, ROBOT_ID_RE, SONAR_NAMES } from "./topics.js";

/**
 * Who is on either end of a topic: the services (their broker accounts, server/broker/serviceAccounts.ts),
 * the blinker (it runs in the cleaner's account) and the browsers (read-only, over the console's broker).
 */
export type Party =
  "console" | "cleaner" | "blinker" | "robot" | "sim" | "devices" | "browser" | "homeassistant";

export interface TopicSpec<S extends z.ZodType = z.ZodType> {
  /** levels separated by `/`; `{robot}`, `{sonar}`, `{target}`, `{component}`, `{house}` stand for one level */
  pattern: string;
  schema: S;
  /** who publishes it */
  from: readonly Party[];
  /** who subscribes to it */
  to: readonly Party[];
  /** whether its publishers retain it (the latest value is what a newcomer needs) */
  retained: boolean;
}

/**
 * The whole MQTT contract (ARCHITECTURE.md §3) in one table: every topic pattern with the schema of its
 * payload and its direction. `MqttBus.publish` and `subscribe` are typed by it, so a payload that does not
 * fit its topic does not compile, and a subscriber's payload is validated against, and typed by, its
 * topic's schema. Build the topic strings through shared/topics.ts (which validates robot ids).
 */
export const TOPIC_TABLE = {
  cmd: { pattern: "ddr/{robot}/cmd", schema: CmdSchema, from: ["console"], to: ["cleaner"], retained: false },
  cmdReply: {
    pattern: "ddr/{robot}/cmd/reply",
    schema: CmdReplySchema,
    from: ["cleaner"],
    to: ["console"],
    retained: false,
  },
  /** carry the robot back, load another room (answered on cmdReply) */
  roomCmd: {
    pattern: "ddr/{robot}/room/cmd",
    schema: RoomCmdSchema,
    from: ["console"],
    to: ["cleaner"],
    retained: false,
  },
  /** the same room command, passed on once the cleaner has made sure no run is going on */
  simCtrl: {
    pattern: "ddr/{robot}/sim/ctrl",
    schema: RoomCmdSchema,
    from: ["cleaner"],
    to: ["sim"],
    retained: false,
  },
  simCtrlReply: {
    pattern: "ddr/{robot}/sim/ctrl/reply",
    schema: CmdReplySchema,
    from: ["sim"],
    to: ["cleaner"],
    retained: false,
  },
  move: {
    pattern: "ddr/{robot}/move",
    schema: MoveSchema,
    from: ["cleaner"],
    to: ["robot"],
    retained: false,
  },
  event: {
    pattern: "ddr/{robot}/event",
    schema: RobotEventSchema,
    from: ["robot"],
    to: ["cleaner"],
    retained: false,
  },
  state: {
    pattern: "ddr/{robot}/state",
    schema: RobotStateSchema,
    from: ["cleaner"],
    to: ["console", "browser"],
    retained: true,
  },
  settings: {
    pattern: "ddr/{robot}/settings",
    schema: RuntimeSettingsSchema,
    from: ["console"],
    to: ["cleaner", "blinker"],
    retained: true,
  },
  log: {
    pattern: "ddr/{robot}/log",
    schema: LogEntrySchema,
    from: ["cleaner"],
    to: ["console", "browser"],
    retained: false,
  },
  scene: {
    pattern: "ddr/{robot}/scene",
    schema: SceneSchema,
    from: ["sim"],
    to: ["browser"],
    retained: true,
  },
  sim: {
    pattern: "ddr/{robot}/sim",
    schema: SimSnapshotSchema,
    from: ["sim"],
    to: ["browser"],
    retained: true,
  },
  /** the default robot's room sonars, on their 2018 names */
  sonar: {
    pattern: "ddr/sensors/{sonar}",
    schema: SonarReadingSchema,
    from: ["robot"],
    to: ["cleaner", "robot", "browser"],
    retained: true,
  },
  /** every other robot's room sonars (docs/fleet.md) */
  robotSonar: {
    pattern: "ddr/{robot}/sensors/{sonar}",
    schema: SonarReadingSchema,
    from: ["robot"],
    to: ["cleaner", "robot", "browser"],
    retained: true,
  },
  thermometer: {
    pattern: "ddr/sensors/thermometer",
    schema: ThermometerReadingSchema,
    from: ["devices"],
    to: ["cleaner", "console", "browser"],
    retained: true,
  },
  clock: {
    pattern: "ddr/sensors/clock",
    schema: ClockReadingSchema,
    from: ["devices"],
    to: ["cleaner", "console", "browser"],
    retained: true,
  },
  /** the default robot's ctrlMsg / ctrlEvent, on their 2018 names */
  ctrl: {
    pattern: "ddr/ctrl/{target}",
    schema: CtrlSchema,
    from: ["blinker"],
    to: ["blinker", "cleaner", "devices", "robot", "browser"],
    retained: false,
  },
  /** every other robot's ctrlMsg / ctrlEvent (docs/fleet.md) */
  robotCtrl: {
    pattern: "ddr/{robot}/ctrl/{target}",
    schema: CtrlSchema,
    from: ["blinker"],
    to: ["blinker", "cleaner", "devices", "robot", "browser"],
    retained: false,
  },
  thermometerSet: {
    pattern: "ddr/devices/thermometer/set",
    schema: ThermometerSetSchema,
    from: ["console"],
    to: ["devices"],
    retained: false,
  },
  clockSet: {
    pattern: "ddr/devices/clock/set",
    schema: ClockSetSchema,
    from: ["console"],
    to: ["devices"],
    retained: false,
  },
  hueLampStatus: {
    pattern: "ddr/devices/hueLamp/status",
    schema: HueLampStatusSchema,
    from: ["devices"],
    to: ["cleaner", "console", "browser"],
    retained: true,
  },
  hueMockLights: {
    pattern: "ddr/devices/hueMock/lights",
    schema: HueMockLightsSchema,
    from: ["devices"],
    to: ["console"],
    retained: true,
  },
  hueMockLinkButton: {
    pattern: "ddr/devices/hueMock/linkbutton",
    schema: HueLinkButtonSchema,
    from: ["console"],
    to: ["devices"],
    retained: false,
  },
  /** the robot as Home Assistant's MQTT vacuum reads it (server/homeassistant, HA's own account) */
  haState: {
    pattern: "ddr/{robot}/ha/state",
    schema: HaStateSchema,
    from: ["console"],
    to: ["homeassistant"],
    retained: true,
  },
  /** START / STOP from Home Assistant, turned by the console into a cmd from user `home-assistant` */
  haCmd: {
    pattern: "ddr/{robot}/ha/cmd",
    schema: HaCmdSchema,
    from: ["homeassistant"],
    to: ["console"],
    retained: false,
  },
  /** a robot's component says it is online or not (also as its last will) */
  presence: {
    pattern: "ddr/{robot}/presence/{component}",
    schema: PresenceSchema,
    from: ["cleaner", "blinker", "robot", "sim"],
    to: ["console", "robot", "browser"],
    retained: true,
  },
  /** a house-wide component says it is online or not (also as its last will) */
  housePresence: {
    pattern: "ddr/presence/{house}",
    schema: PresenceSchema,
    from: ["console", "devices"],
    to: ["console", "browser"],
    retained: true,
  },
} as const satisfies Record<string, TopicSpec>;

export type TopicName = keyof typeof TOPIC_TABLE;

declare const topicBrand: unique symbol;
/**
 * A topic string that is known to be one of topic `K`'s (or a filter within it): only shared/topics.ts and
 * `topicFilter` make them, so `publish(topic, payload)` can check the payload against `K`'s schema.
 */
export type Topic<K extends TopicName> = string & { readonly [topicBrand]: K };

/** What a publisher of topic `K` sends (the schema's input: fields with defaults may be left out). */
export type TopicInput<K extends TopicName> = K extends TopicName
  ? z.input<(typeof TOPIC_TABLE)[K]["schema"]>
  : never;
/** What a subscriber of topic `K` receives, validated. */
export type TopicPayload<K extends TopicName> = K extends TopicName
  ? z.output<(typeof TOPIC_TABLE)[K]["schema"]>
  : never;

/** The values one `{slot}` of a pattern may take: a robot id, or one name of a fixed list. */
const SLOTS: Record<string, (level: string) => boolean> = {
  robot: (level) => ROBOT_ID_RE.test(level),
  sonar: (level) => (SONAR_NAMES as readonly string[]).includes(level),
  target: (level) => (CTRL_TARGETS as readonly string[]).includes(level),
  component: (level) => (ROBOT_COMPONENTS as readonly string[]).includes(level),
  house: (level) => (HOUSE_COMPONENTS as readonly string[]).includes(level),
};

type Level = { literal: string } | { slot: (level: string) => boolean; robot: boolean };

const LEVELS = new Map<TopicName, Level[]>(
  (Object.keys(TOPIC_TABLE) as TopicName[]).map((name) => [
    name,
    TOPIC_TABLE[name].pattern.split("/").map((part): Level => {
      const slot = /^\{(\w+)\}$/.exec(part)?.[1];
      if (slot === undefined) return { literal: part };
      const accepts = SLOTS[slot];
      if (!accepts) throw new Error(`topic ${name}: unknown slot {${slot}}`);
      return { slot: accepts, robot: slot === "robot" };
    }),
  ]),
);

/** Whether topic entry `levels` holds every topic `parts` matches (a filter's `+` may stand for a slot). */
function holds(levels: readonly Level[], parts: readonly string[]): boolean {
  return (
    levels.length === parts.length &&
    levels.every((level, i) => {
      const part = parts[i] ?? "";
      return "literal" in level ? level.literal === part : part === "+" || level.slot(part);
    })
  );
}

/**
 * Whether the filter's `+` reaches into topic entry `levels` (`ddr/sensors/+` reaches the thermometer's
 * topic). A robot slot matching a fixed level of the filter does not count: a robot named "presence" has
 * topics under `ddr/presence/`, told apart from the house's presence by their last level.
 */
function reaches(levels: readonly Level[], parts: readonly string[]): boolean {
  return (
    levels.length === parts.length &&
    levels.every((level, i) => {
      const part = parts[i] ?? "";
      if (part === "+") return true;
      return "literal" in level ? level.literal === part : !level.robot && level.slot(part);
    })
  );
}

/**
 * The one entry of the table that holds every topic `filter` matches, or null: none holds it, or its `+`
 * spans more than one entry (`ddr/sensors/+`: sonars, thermometer and clock have different payloads). The
 * slots' value lists keep the patterns apart, also for a robot named like a fixed level:
 * `ddr/sensors/state` is robot "sensors"'s state, not a sensor.
 */
export function topicNameOf(filter: string): TopicName | null {
  const parts = filter.split("/");
  const entries = [...LEVELS];
  const holders = entries.filter(([, levels]) => holds(levels, parts));
  // Two entries holding one topic would be a bug of the table: refuse to guess.
  if (holders.length > 1)
    throw new Error(`topic table: "${filter}" is in ${holders.map(([name]) => name).join(" and ")}`);
  const holder = holders[0];
  if (!holder) return null;
  const spans = entries.some(([name, levels]) => name !== holder[0] && reaches(levels, parts));
  return spans ? null : holder[0];
}

/** The schema of the payloads on `filter`; throws, naming the filter, when no one topic of the table holds it. */
export function topicSchemaOf(filter: string): z.ZodType {
  const name = topicNameOf(filter);
  if (name === null)
    throw new Error(`"${filter.slice(0, 100)}" is not within one topic of shared/topicTable.ts`);
  return TOPIC_TABLE[name].schema;
}

/**
 * Every topic of `name`, for every robot: its pattern with `+` for each slot (`ddr/+/state`). Throws for an
 * entry whose filter would span others too (the default robot's sonars: `ddr/sensors/+` is every sensor's;
 * subscribe to `topics.sensor("sonar1")` and `"sonar2"`).
 */
export function topicFilter<K extends TopicName>(name: K): Topic<K> {
  const filter = TOPIC_TABLE[name].pattern.replace(/\{\w+\}/g, "+");
  if (topicNameOf(filter) !== name)
    throw new Error(`topic ${name} has no filter of its own: "${filter}" spans others`);
  return filter as Topic<K>;
}

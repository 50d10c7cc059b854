import { describe, expect, it } from "vitest";
import { SERVICE_PUBLISH, SERVICE_ROLES, type ServiceRole } from "../../../server/broker/serviceAccounts.js";
import { haRights } from "../../../server/homeassistant/haRights.js";
import { topicMatches } from "../../../server/mqtt/topicMatches.js";
import {
  TOPIC_TABLE,
  topicFilter,
  topicNameOf,
  type Party,
  type TopicName,
} from "../../../shared/topicTable.js";
import {
  BROWSER_RETAINED_FILTERS,
  BROWSER_SUBSCRIBE_FILTERS,
  CTRL_TARGETS,
  HOUSE_COMPONENTS,
  ROBOT_COMPONENTS,
  SONAR_NAMES,
  topics,
} from "../../../shared/topics.js";

const NAMES = Object.keys(TOPIC_TABLE) as TopicName[];
/** robot ids that spell a fixed level of some topic: the table must still tell their topics apart */
const ROBOTS = ["ddr", "ddr-2", "sensors", "ctrl", "devices", "presence", "cmd", "state"];

/** Every topic shared/topics.ts builds, with the table entry it must belong to. */
function everyTopic(): Array<[string, TopicName]> {
  const out: Array<[string, TopicName]> = [
    [topics.sensor("thermometer"), "thermometer"],
    [topics.sensor("clock"), "clock"],
    [topics.deviceSet("thermometer"), "thermometerSet"],
    [topics.deviceSet("clock"), "clockSet"],
    [topics.hueLampStatus(), "hueLampStatus"],
    [topics.hueMockLights(), "hueMockLights"],
    [topics.hueMockLinkButton(), "hueMockLinkButton"],
    ...HOUSE_COMPONENTS.map((c): [string, TopicName] => [topics.housePresence(c), "housePresence"]),
    ...SONAR_NAMES.map((n): [string, TopicName] => [topics.sensor(n), "sonar"]),
    ...CTRL_TARGETS.map((t): [string, TopicName] => [topics.ctrl(t), "ctrl"]),
  ];
  for (const r of ROBOTS) {
    const perRobot = [
      "cmd",
      "cmdReply",
      "move",
      "event",
      "state",
      "settings",
      "log",
      "scene",
      "sim",
    ] as const;
    for (const name of perRobot) out.push([topics[name](r), name]);
    for (const c of ROBOT_COMPONENTS) out.push([topics.presence(r, c), "presence"]);
    for (const n of SONAR_NAMES) out.push([topics.roomSonar(r, "default", n), "robotSonar"]);
    for (const t of CTRL_TARGETS) out.push([topics.robotCtrl(r, "default", t), "robotCtrl"]);
  }
  return out;
}

/** One topic of entry `name`: each slot of its pattern filled with a value it takes. */
function sampleTopic(name: TopicName): string {
  const sample: Record<string, string> = {
    robot: "ddr2",
    sonar: "sonar1",
    target: "blinker",
    component: "sim",
    house: "console",
  };
  return TOPIC_TABLE[name].pattern.replace(/\{(\w+)\}/g, (_, slot: string) => sample[slot] ?? "?");
}

/**
 * The blinker publishes through the cleaner's broker account; browsers have none; Home Assistant has an
 * account of its own (server/homeassistant/haRights.ts), not a service role's.
 */
const roleOf = (p: Party): ServiceRole | null =>
  p === "blinker" ? "cleaner" : p === "browser" || p === "homeassistant" ? null : p;

describe("the topic table", () => {
  it("places every topic the builders make in its one entry, also for robots named like a fixed level", () => {
    for (const [topic, name] of everyTopic()) expect(topicNameOf(topic), topic).toBe(name);
  });

  it("gives each entry a wildcard filter within that entry only", () => {
    expect(topicFilter("state")).toBe("ddr/+/state");
    expect(topicFilter("presence")).toBe("ddr/+/presence/+");
    expect(topicFilter("housePresence")).toBe("ddr/presence/+");
    for (const name of NAMES.filter((n) => n !== "sonar"))
      expect(topicNameOf(topicFilter(name)), name).toBe(name);
    // the default robot's sonars share `ddr/sensors/+` with the thermometer and the clock
    expect(() => topicFilter("sonar")).toThrow(
      'topic sonar has no filter of its own: "ddr/sensors/+" spans others',
    );
  });

  it("holds no filter that spans several entries, nor one outside the contract", () => {
    for (const filter of [
      "ddr/sensors/+",
      "ddr/+/+",
      "#",
      "ddr/#",
      "ddr/+/sensors/thermometer",
      "test/marker",
    ])
      expect(topicNameOf(filter), filter).toBeNull();
  });

  it("agrees with the broker's accounts: a role may publish exactly the topics that name it as a publisher", () => {
    for (const role of SERVICE_ROLES)
      for (const filter of SERVICE_PUBLISH[role]) {
        const name = topicNameOf(filter);
        expect(name, `${role}: ${filter}`).not.toBeNull();
        expect(TOPIC_TABLE[name as TopicName].from.map(roleOf), `${role}: ${filter}`).toContain(role);
      }
    // Home Assistant's topics are granted with discovery only (haRights), on top of the console's own rights.
    const ha = haRights("homeassistant");
    const rightsOf = (role: ServiceRole) => [
      ...SERVICE_PUBLISH[role],
      ...(role === "console" ? ha.console.publish : []),
    ];
    for (const name of NAMES)
      for (const role of TOPIC_TABLE[name].from.map(roleOf).filter((r) => r !== null))
        expect(
          rightsOf(role).some((f) => topicNameOf(f) === name),
          `${name} from ${role}`,
        ).toBe(true);
    for (const filter of ha.homeAssistant.publish.filter((f) => f.startsWith("ddr/")))
      expect(TOPIC_TABLE[topicNameOf(filter) as TopicName].from, filter).toContain("homeassistant");
  });

  it("agrees with what browsers read: every entry for browsers is bridged, retained ones as retained", () => {
    for (const name of NAMES) {
      const { to, retained } = TOPIC_TABLE[name];
      const topic = sampleTopic(name);
      expect(topicNameOf(topic), topic).toBe(name);
      const bridged = BROWSER_SUBSCRIBE_FILTERS.some((f) => topicMatches(f, topic));
      expect(bridged, `${name} is read by browsers`).toBe((to as readonly Party[]).includes("browser"));
      // Presence is retained at the broker but not kept as retained by the console's bridge (BROWSER_RETAINED_FILTERS):
      // browsers learn it from GET /api/robots first. Every other retained topic is kept.
      if (bridged && name !== "presence" && name !== "housePresence")
        expect(
          BROWSER_RETAINED_FILTERS.some((f) => topicMatches(f, topic)),
          name,
        ).toBe(retained);
    }
  });
});

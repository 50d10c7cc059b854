import mqtt, { type MqttClient } from "mqtt";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { rejectedInput } from "../../shared/rejectedInput.js";
import type { Cmd } from "../../shared/messages.js";
import { topics } from "../../shared/topics.js";
import { eventually } from "../helpers/eventually.js";
import { startTestSystem, TEST_PASSWORD, type TestSystem } from "../helpers/testSystem.js";

const HA = { username: "home-assistant-mqtt", password: "ha-password-for-tests" };

// The option keys Home Assistant documents (home-assistant.io/integrations/vacuum.mqtt, sensor.mqtt,
// binary_sensor.mqtt, mqtt#discovery): a discovery config may use only these.
const AVAILABILITY_KEYS = [
  "availability",
  "availability_mode",
  "availability_template",
  "availability_topic",
];
const ENTITY_KEYS = [
  ...AVAILABILITY_KEYS,
  "device",
  "enabled_by_default",
  "encoding",
  "entity_category",
  "entity_picture",
  "icon",
  "json_attributes_template",
  "json_attributes_topic",
  "name",
  "object_id",
  "default_entity_id",
  "payload_available",
  "payload_not_available",
  "platform",
  "qos",
  "unique_id",
  "state_topic",
];
const VACUUM_KEYS = new Set([
  ...ENTITY_KEYS,
  "command_topic",
  "fan_speed_list",
  "payload_clean_spot",
  "payload_locate",
  "payload_pause",
  "payload_return_to_base",
  "payload_start",
  "payload_stop",
  "retain",
  "send_command_topic",
  "set_fan_speed_topic",
  "supported_features",
]);
const SENSOR_KEYS = new Set([
  ...ENTITY_KEYS,
  "device_class",
  "expire_after",
  "force_update",
  "last_reset_value_template",
  "options",
  "state_class",
  "suggested_display_precision",
  "unit_of_measurement",
  "value_template",
]);
const BINARY_SENSOR_KEYS = new Set([
  ...ENTITY_KEYS,
  "device_class",
  "expire_after",
  "force_update",
  "off_delay",
  "payload_off",
  "payload_on",
  "value_template",
]);
const DEVICE_KEYS = new Set([
  "configuration_url",
  "connections",
  "hw_version",
  "identifiers",
  "manufacturer",
  "model",
  "model_id",
  "name",
  "serial_number",
  "suggested_area",
  "sw_version",
  "via_device",
]);
const AVAILABILITY_ITEM_KEYS = new Set([
  "payload_available",
  "payload_not_available",
  "topic",
  "value_template",
]);
const VACUUM_FEATURES = new Set([
  "start",
  "stop",
  "pause",
  "return_home",
  "battery",
  "status",
  "locate",
  "clean_spot",
  "fan_speed",
  "send_command",
]);
const VACUUM_STATES = new Set(["cleaning", "docked", "paused", "idle", "returning", "error"]);

type Config = Record<string, unknown>;

function keysWithin(config: Config, allowed: Set<string>, what: string): void {
  const extra = Object.keys(config).filter((k) => !allowed.has(k));
  expect(extra, `${what}: keys Home Assistant does not document`).toEqual([]);
}

function connectHa(url: string): Promise<MqttClient> {
  return new Promise((resolve, reject) => {
    const c = mqtt.connect(url, { ...HA, protocolVersion: 4, reconnectPeriod: 0, clientId: "ha-under-test" });
    c.once("connect", () => resolve(c));
    c.once("error", reject);
  });
}

/**
 * Home Assistant's MQTT discovery against the whole system (HA_DISCOVERY=true, the embedded broker with HA's
 * own account): a client that behaves as HA does reads the discovery configs, checks them against HA's
 * documented schemas, follows the state topic, and starts and stops a run on the command topic.
 */
describe("Home Assistant discovery", () => {
  let t: TestSystem;
  let ha: MqttClient;
  const messages = new Map<string, string>();

  beforeAll(async () => {
    t = await startTestSystem({
      haDiscovery: true,
      haMqttUsername: HA.username,
      haMqttPassword: HA.password,
    });
    ha = await connectHa(`mqtt://127.0.0.1:${t.system.ports.mqtt}`);
    ha.on("message", (topic, payload) => messages.set(topic, payload.toString("utf8")));
    await ha.subscribeAsync(["homeassistant/+/+/+/config", "ddr/+/ha/state", "ddr/+/presence/cleaner"]);
    await eventually(
      () => [...messages.keys()].filter((k) => k.endsWith("/config")).length === 5,
      "5 configs",
    );
  });
  afterAll(async () => {
    await ha.endAsync(true);
    await t.stop();
  });

  const config = (topic: string) => JSON.parse(messages.get(topic) ?? "null") as Config;

  it("announces one vacuum (state schema, start and stop only) with HA's documented keys", () => {
    const v = config("homeassistant/vacuum/ddr_ddr/vacuum/config");
    keysWithin(v, VACUUM_KEYS, "vacuum");
    expect(v).toMatchObject({
      unique_id: "ddr_ddr_vacuum",
      state_topic: "ddr/ddr/ha/state",
      command_topic: "ddr/ddr/ha/cmd",
      payload_start: '{"cmd":"start"}',
      payload_stop: '{"cmd":"stop"}',
      supported_features: ["start", "stop"],
    });
    expect((v.supported_features as string[]).every((f) => VACUUM_FEATURES.has(f))).toBe(true);
    expect(v).not.toHaveProperty("schema"); // the state schema is the only one HA has kept
    const device = v.device as Config;
    keysWithin(device, DEVICE_KEYS, "device");
    expect(device.identifiers).toEqual(["ddr_ddr"]);
    const availability = v.availability as Config[];
    expect(availability).toHaveLength(1);
    keysWithin(availability[0] as Config, AVAILABILITY_ITEM_KEYS, "availability");
    expect(availability[0]?.topic).toBe("ddr/ddr/presence/cleaner");
  });

  it("announces the sensors and the lamp's binary sensor in the same device, with HA's documented keys", () => {
    const device = config("homeassistant/vacuum/ddr_ddr/vacuum/config").device;
    for (const [entity, unit] of [
      ["progress", "%"],
      ["temperature", "°C"],
      ["last_run", undefined],
    ] as const) {
      const s = config(`homeassistant/sensor/ddr_ddr/${entity}/config`);
      keysWithin(s, SENSOR_KEYS, entity);
      expect(s.state_topic, entity).toBe("ddr/ddr/ha/state");
      expect(s.value_template, entity).toBe(`{{ value_json.${entity} }}`);
      expect(s.unit_of_measurement, entity).toBe(unit);
      expect(s.device, entity).toEqual(device);
    }
    expect(config("homeassistant/sensor/ddr_ddr/temperature/config").device_class).toBe("temperature");
    const lamp = config("homeassistant/binary_sensor/ddr_ddr/lamp/config");
    keysWithin(lamp, BINARY_SENSOR_KEYS, "lamp");
    expect(lamp).toMatchObject({ payload_on: "ON", payload_off: "OFF", device_class: "light" });
    expect(lamp).not.toHaveProperty("command_topic"); // read-only
    expect(lamp.device).toEqual(device);
  });

  it("starts and stops a run from HA's command topic, as user home-assistant, and reports HA's states", async () => {
    const haState = () => JSON.parse(messages.get("ddr/ddr/ha/state") ?? "{}") as Record<string, unknown>;
    await eventually(() => haState().state === "idle", "HA state idle");
    expect(VACUUM_STATES.has(haState().state as string)).toBe(true);
    // availability: HA's template reads `online` from the cleaner's retained presence
    await eventually(() => messages.has("ddr/ddr/presence/cleaner"), "the cleaner's presence");
    expect(JSON.parse(messages.get("ddr/ddr/presence/cleaner") ?? "{}")).toMatchObject({ online: true });

    const cmds: Cmd[] = [];
    await (await t.system.connectBus("ha-cmd-watcher")).subscribe(topics.cmd("ddr"), (c) => cmds.push(c));
    const v = config("homeassistant/vacuum/ddr_ddr/vacuum/config");
    await ha.publishAsync(v.command_topic as string, v.payload_start as string, { qos: 1 });
    await t.runUntil(() => t.latest().phase === "cleaning", { what: "cleaning after HA's START" });
    expect(t.latest().user).toBe("home-assistant");
    // the console's own command, stamped as the dashboard's are: a cleaner that got it late would refuse it
    expect(cmds.map(({ cmd, user, ts }) => ({ cmd, user, stamped: typeof ts === "number" }))).toEqual([
      { cmd: "start", user: "home-assistant", stamped: true },
    ]);
    await t.runFor(2000);
    await eventually(() => haState().state === "cleaning", "HA state cleaning");

    await ha.publishAsync(v.command_topic as string, v.payload_stop as string, { qos: 1 });
    await t.runUntil(() => t.latest().phase === "stopped", { what: "stopped after HA's STOP" });
    await eventually(() => haState().state === "idle" && haState().last_run === "stopped: user", "HA idle");
    expect((await t.api.login("admin", TEST_PASSWORD)).status).toBe(200);
    const history = await t.api.json<{ runs: Array<{ user: string }> }>("GET", "/api/history?robot=ddr");
    expect(history.body.runs[0]?.user).toBe("home-assistant");
  });

  it("empties the retained configs of a robot that is no longer in the fleet", async () => {
    const tools = await t.system.connectBus("test-ha-tools");
    const gone = "homeassistant/vacuum/ddr_gone/vacuum/config";
    await tools.publishRaw(gone, JSON.stringify({ unique_id: "ddr_gone_vacuum" }), { retain: true });
    await eventually(() => messages.get(gone) === "", "the bridge to empty the gone robot's config");
    // a new subscriber (HA after a restart) finds nothing retained for it
    const seen: string[] = [];
    const probe = await t.system.connectBus("test-ha-probe");
    await probe.subscribeRaw("homeassistant/vacuum/+/vacuum/config", (topic) => seen.push(topic));
    await t.settle();
    expect(seen).toEqual(["homeassistant/vacuum/ddr_ddr/vacuum/config"]);
  });

  it("refuses and counts a publish of HA's account outside its command topic", async () => {
    const before = rejectedInput.snapshot().broker["publish-denied"];
    const rogue = await new Promise<MqttClient>((resolve, reject) => {
      const c = mqtt.connect(`mqtt://127.0.0.1:${t.system.ports.mqtt}`, {
        ...HA,
        reconnectPeriod: 0,
        clientId: "ha-rogue",
      });
      c.once("connect", () => resolve(c));
      c.once("error", reject);
    });
    const closed = new Promise<void>((resolve) => rogue.once("close", () => resolve()));
    rogue.publish("ddr/ddr/cmd", JSON.stringify({ cmd: "start", id: "x1", user: "admin" }), { qos: 1 });
    await closed;
    expect(rejectedInput.snapshot().broker["publish-denied"]).toBe(before + 1);
    await expect(ha.subscribeAsync("ddr/ddr/cmd")).rejects.toThrow(/Subscribe error/);
    rogue.end(true);
  });
});

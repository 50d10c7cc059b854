import { mkdir, readFile, stat, writeFile } from "node:fs/promises";
import path from "node:path";
import { afterEach, describe, expect, it } from "vitest";
import { RobotStateSchema } from "../../../shared/state.js";
import { closed, connectMqtt, startConsoleSystem, type ConsoleSystem } from "./harness.js";
import { eventually } from "../../helpers/eventually.js";

const ACCOUNT_RE = /^[A-Za-z0-9_-]{16,}$/;

/** The services' MQTT accounts: generated per role at first start, an older file kept, one configured account. */
describe("service accounts", () => {
  let t: ConsoleSystem | undefined;
  afterEach(async () => {
    await t?.stop();
    t = undefined;
  });

  it("generates one account per role into DATA_DIR/secrets.json (0600), reused at the next start", async () => {
    t = await startConsoleSystem();
    const file = path.join(t.dataDir, "secrets.json");
    const first = JSON.parse(await readFile(file, "utf8")) as {
      sessionSecret: string;
      services: Record<string, { username: string; password: string }>;
    };
    expect(Object.keys(first.services).sort()).toEqual(["cleaner", "console", "devices", "robot", "sim"]);
    for (const a of Object.values(first.services)) expect(a.password).toMatch(ACCOUNT_RE);
    expect(new Set(Object.values(first.services).map((a) => a.password)).size).toBe(5);
    expect((await stat(file)).mode & 0o777).toBe(0o600);
    expect((await stat(path.join(t.dataDir, "console.db"))).mode & 0o777).toBe(0o600);
    await t.restart();
    expect(JSON.parse(await readFile(file, "utf8"))).toEqual(first);
  });

  it("keeps an older secrets file's session secret and account (as the robot's), adding the rest", async () => {
    t = await startConsoleSystem();
    await t.system.stop();
    const file = path.join(t.dataDir, "secrets.json");
    const old = {
      sessionSecret: "s".repeat(43),
      mqtt: { username: "ddr-service", password: "an-old-service-password" },
    };
    await mkdir(t.dataDir, { recursive: true });
    await writeFile(file, JSON.stringify(old), { mode: 0o600 });
    await t.restart();
    const now = JSON.parse(await readFile(file, "utf8")) as typeof old & {
      services: Record<string, { username: string }>;
    };
    expect(now.sessionSecret).toBe(old.sessionSecret);
    expect(now.mqtt).toEqual(old.mqtt);
    expect(now.services.robot).toEqual(old.mqtt);
    // The old account now has the robot's rights: events yes, moves no.
    const url = `mqtt://127.0.0.1:${t.system.ports.mqtt}`;
    const robot = await connectMqtt(url, { ...old.mqtt, clientId: "old-account" });
    await robot.publishAsync("ddr/ddr/event", JSON.stringify({ type: "connection", connected: true }), {
      qos: 1,
    });
    const gone = closed(robot);
    robot.publish("ddr/ddr/move", JSON.stringify({ move: "w", ms: 500, seq: 1 }), { qos: 1 });
    await gone;
  });

  it("uses MQTT_USERNAME/MQTT_PASSWORD as the one account of every role when they are set", async () => {
    const single = { username: "site-account", password: "a-site-wide-password" };
    t = await startConsoleSystem({ mqttUsername: single.username, mqttPassword: single.password });
    const url = `mqtt://127.0.0.1:${t.system.ports.mqtt}`;
    const c = await connectMqtt(url, { ...single, clientId: "site" });
    const states: unknown[] = [];
    c.on("message", (_topic, payload) => states.push(RobotStateSchema.parse(JSON.parse(payload.toString()))));
    await c.subscribeAsync("ddr/ddr/state", { qos: 1 });
    await eventually(() => states.length > 0, "the cleaner's state, published with the single account");
    await c.publishAsync("ddr/ddr/settings", "{}", { qos: 1 }); // no per-role limits on this account
    expect(c.connected).toBe(true);
    c.end(true);
  });
});

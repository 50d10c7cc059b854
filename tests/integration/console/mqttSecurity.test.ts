import type { MqttClient } from "mqtt";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import type { Move } from "../../../shared/messages.js";
import type { MqttBus } from "../../../server/mqtt/MqttBus.js";
import {
  browserMqtt,
  closed,
  connectMqtt,
  startConsoleSystem,
  upgradeStatus,
  type ConsoleSystem,
} from "./harness.js";
import { eventually } from "../../helpers/eventually.js";
import { topics } from "../../../shared/topics.js";

/**
 * The broker of the whole system with its generated per-role accounts: who may connect, subscribe and
 * publish, over TCP and over the console's WebSocket.
 */
describe("the broker in the system", () => {
  let t: ConsoleSystem;
  let tcpUrl: string;
  let watcher: MqttBus;
  const moves: Move[] = [];
  const clients: MqttClient[] = [];
  const keep = (c: MqttClient) => {
    clients.push(c);
    return c;
  };

  beforeAll(async () => {
    // two robots: the broker takes a fleet robot's topics (ddr/ddr2/…) only for a robot of ROBOTS
    t = await startConsoleSystem({ robots: ["ddr", "ddr2"] });
    tcpUrl = `mqtt://127.0.0.1:${t.system.ports.mqtt}`;
    // The robot's side of ddr/ddr/move: whatever reaches the robot adapter reaches this too.
    watcher = await t.system.connectBus("move-watcher", "robot");
    await watcher.subscribe(topics.move("ddr"), (m) => moves.push(m));
  });
  afterAll(async () => {
    for (const c of clients) c.end(true);
    await t?.stop();
  });

  it("refuses anonymous and wrong-password clients over TCP", async () => {
    await expect(connectMqtt(tcpUrl)).rejects.toThrow(/Not authorized|Bad username/i);
    const cleaner = t.account("cleaner");
    await expect(connectMqtt(tcpUrl, { username: cleaner.username, password: "wrong" })).rejects.toThrow(
      /Bad username or password/i,
    );
    expect((await connectMqtt(tcpUrl, cleaner).then(keep)).connected).toBe(true);
  });

  it("refuses a WebSocket without a session, with a stale one, or from another origin (401)", async () => {
    const api = await t.login();
    const cookie = api.cookieHeader();
    expect(await upgradeStatus(t.wsUrl, { origin: t.url })).toBe(401);
    expect(await upgradeStatus(t.wsUrl, { cookie, origin: "http://evil.example" })).toBe(401);
    expect(await upgradeStatus(t.wsUrl, { cookie, origin: t.url })).toBe(101);
    await api.request("POST", "/api/logout");
    expect(await upgradeStatus(t.wsUrl, { cookie, origin: t.url })).toBe(401);
    await expect(connectMqtt(t.wsUrl)).rejects.toThrow(/401|Unexpected server response|closed before/);
  });

  it("lets a logged-in browser read state, sensors and ctrl, but never subscribe to # or to moves", async () => {
    const api = await t.login();
    const browser = keep(await browserMqtt(t, api));
    const state = new Promise<string>((resolve) => browser.once("message", (topic) => resolve(topic)));
    const allowedFilters = [
      "ddr/ddr/state",
      "ddr/+/log",
      "ddr/sensors/+",
      "ddr/ctrl/hueLamp",
      "ddr/+/sensors/+", // a fleet robot's own sonars and ctrl
      "ddr/ddr2/ctrl/hueLamp",
    ];
    for (const allowed of allowedFilters)
      expect(
        (await browser.subscribeAsync(allowed)).map((g) => g.qos),
        allowed,
      ).toEqual([0]);
    expect(await state).toBe("ddr/ddr/state"); // the retained state arrives
    // SUBACK 0x80 (MQTT 3.1.1 §3.9.3) for each of these
    for (const refused of ["#", "ddr/#", "+/+/+", "ddr/ddr/move", "ddr/+/cmd", "ddr/ddr/settings", "$SYS/#"])
      await expect(browser.subscribeAsync(refused), refused).rejects.toThrow(/Subscribe error/);
  });

  it("never lets a browser's publish to ddr/ddr/move reach the robot", async () => {
    const api = await t.login();
    const browser = await browserMqtt(t, api);
    const gone = closed(browser);
    browser.publish("ddr/ddr/move", JSON.stringify({ move: "w", ms: 500, seq: 1 }), { qos: 1 });
    await gone; // aedes closes a client whose publish it refuses, after dropping the message
    // A service marker after it: once it has arrived, anything published before would have too.
    const cleaner = keep(await connectMqtt(tcpUrl, { ...t.account("cleaner"), clientId: "marker" }));
    await cleaner.publishAsync("ddr/ddr/move", JSON.stringify({ move: "h", ms: 0, seq: 999 }), { qos: 1 });
    await eventually(() => moves.length > 0, "the cleaner's marker move");
    expect(moves).toEqual([{ move: "h", ms: 0, seq: 999 }]); // the marker only
    expect(t.system.sim?.world.isMoving()).toBe(false);
  });

  // A persistent session (clean: false) outlives its connection: the broker kept its QoS 1 subscriptions and
  // queued every matching message for it, without limit, for ever. So a logged-in browser reconnecting under
  // new client ids left one growing queue behind per id, each taking the whole state stream.
  it("refuses a browser's persistent session (clean: false); a clean one connects", async () => {
    const api = await t.login();
    const ws = { headers: { cookie: api.cookieHeader(), origin: t.url } };
    await expect(
      connectMqtt(t.wsUrl, { wsOptions: ws, clean: false, clientId: "browser-persistent" }),
    ).rejects.toThrow(/Not authorized/i);
    const clean = await connectMqtt(t.wsUrl, { wsOptions: ws, clientId: "browser-clean" });
    expect(clean.connected).toBe(true);
    clean.end(true);
  });

  it("lets each service publish only its own topics", async () => {
    const seen: number[] = []; // the case numbers delivered
    const all = await t.system.connectBus("acl-watcher");
    await all.subscribeUntyped("ddr/#", (v) => {
      const n = (v as { aclCase?: unknown } | null)?.aclCase;
      if (typeof n === "number") seen.push(n);
    });
    const cases: Array<[role: Parameters<ConsoleSystem["account"]>[0], topic: string, ok: boolean]> = [
      ["devices", "ddr/sensors/clock", true],
      ["devices", "ddr/ddr/move", false],
      ["console", "ddr/ddr/cmd", true],
      ["console", "ddr/ddr/move", false],
      ["robot", "ddr/ddr/event", true],
      ["robot", "ddr/ddr/cmd", false],
      ["sim", "ddr/ddr/state", false],
      ["cleaner", "ddr/ctrl/blinker", true],
      ["cleaner", "ddr/ddr2/ctrl/hueLamp", true], // a fleet robot's own ctrl
      ["robot", "ddr/ddr2/sensors/sonar1", true], // and its room's sonar
      ["robot", "ddr/ddr2/ctrl/robotLed", false],
      ["devices", "ddr/ddr2/sensors/sonar2", false],
      ["cleaner", "ddr/ddr2/sensors/sonar1", false],
      ["cleaner", "ddr/ddr/settings", false],
      ["devices", "ddr/ddr/settings", false],
    ];
    for (const [i, [role, topic, ok]] of cases.entries()) {
      const c = await connectMqtt(tcpUrl, { ...t.account(role), clientId: `acl-${i}` });
      const gone = closed(c);
      const sent = c.publishAsync(topic, JSON.stringify({ aclCase: i }), { qos: 1 }).then(
        () => "acked",
        () => "refused",
      );
      const outcome = await Promise.race([sent, gone.then(() => "refused")]);
      expect(outcome, `${role} → ${topic}`).toBe(ok ? "acked" : "refused");
      c.end(true);
    }
    const allowed = [...cases.entries()].filter(([, c]) => c[2]).map(([i]) => i);
    await eventually(() => allowed.every((i) => seen.includes(i)), "the allowed publishes");
    expect(seen.sort((a, b) => a - b)).toEqual(allowed); // and none of the refused ones
  });

  it("refuses an oversized payload and a topic deeper than 8 levels", async () => {
    const big = await connectMqtt(tcpUrl, { ...t.account("devices"), clientId: "big" });
    const bigGone = closed(big);
    big.publish("ddr/sensors/thermometer", Buffer.alloc(70 * 1024, 0x20), { qos: 1 });
    await bigGone;
    const deep = await connectMqtt(tcpUrl, { ...t.account("devices"), clientId: "deep" });
    await expect(deep.subscribeAsync("a/b/c/d/e/f/g/h/i")).rejects.toThrow();
    deep.end(true);
  });
});

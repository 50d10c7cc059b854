import http from "node:http";
import type { AddressInfo } from "node:net";
import { afterEach, describe, expect, it } from "vitest";
import { MqttBroker } from "../../../server/broker/MqttBroker.js";
import { HueLampAdapter } from "../../../server/devices/hue/HueLampAdapter.js";
import { HueRestClient } from "../../../server/devices/hue/HueRestClient.js";
import { MockHueBridge } from "../../../server/devices/hue-mock/MockHueBridge.js";
import { MqttBus } from "../../../server/mqtt/MqttBus.js";
import { VirtualClock } from "../../../shared/clock.js";
import { silentLogger } from "../../../shared/logger.js";
import type { HueLampStatus } from "../../../shared/messages.js";
import { topics } from "../../../shared/topics.js";
import { FakeBus } from "../../unit/server/devices/FakeBus.js";
import { RecordingLogger } from "../../helpers/RecordingLogger.js";

const USER = "ddr-test-user";
const STATUS = topics.hueLampStatus();

interface Rig {
  clock: VirtualClock;
  bridge: MockHueBridge;
  client: HueRestClient;
  bus: FakeBus;
  log: RecordingLogger;
  lamp: HueLampAdapter;
  /** real time, briefly: until no request is in flight (but those the bridge holds on purpose) */
  quiet(): Promise<void>;
  /** move virtual time by ms, timer by timer, waiting for the HTTP traffic at each */
  runFor(ms: number): Promise<void>;
  puts(): Array<{ body: unknown; at: number }>;
  lampOn(): boolean;
  status(): HueLampStatus;
}

const rigs: Rig[] = [];

async function rig(
  opts: { username?: string; light?: string; strict?: boolean; bridgeUrl?: string } = {},
): Promise<Rig> {
  const clock = new VirtualClock(0);
  const bridge = new MockHueBridge({
    host: "127.0.0.1",
    port: 0,
    clock,
    logger: silentLogger,
    whitelist: [USER],
    strictRateLimit: opts.strict ?? false,
  });
  await bridge.start();
  const client = new HueRestClient({
    bridgeUrl: opts.bridgeUrl ?? bridge.url,
    username: opts.username ?? USER,
    clock,
    timeoutMs: 3000,
  });
  const bus = new FakeBus();
  const log = new RecordingLogger();
  const lamp = new HueLampAdapter({
    bus,
    client,
    light: opts.light ?? "1",
    brightness: 254,
    clock,
    logger: log,
    minIntervalMs: 100,
    retryMs: 250,
    maxRetryMs: 5000,
    unreachableAfter: 3,
  });
  const quiet = async () => {
    for (let turns = 0, still = 0; still < 3; turns++) {
      if (turns > 20_000) throw new Error("HTTP traffic did not settle");
      await new Promise<void>((resolve) => setImmediate(resolve));
      still = client.pending <= bridge.stalled ? still + 1 : 0;
    }
  };
  const runFor = async (ms: number) => {
    const end = clock.now() + ms;
    for (;;) {
      await quiet();
      const next = clock.nextAt();
      if (next === null || next > end) break;
      clock.advanceTo(next);
    }
    clock.advanceTo(end);
    await quiet();
  };
  const r: Rig = {
    clock,
    bridge,
    client,
    bus,
    log,
    lamp,
    quiet,
    runFor,
    puts: () =>
      bridge.requests
        .filter((q) => q.method === "PUT")
        .map((q) => ({ body: JSON.parse(q.body) as unknown, at: q.at })),
    lampOn: () => bridge.model.lights.get("1")?.state.on ?? false,
    status: () => bus.last(STATUS) as HueLampStatus,
  };
  rigs.push(r);
  await lamp.start();
  await quiet();
  return r;
}

afterEach(async () => {
  for (const r of rigs.splice(0)) {
    r.lamp.stop();
    await r.bridge.stop();
  }
});

const ON = { on: true, bri: 254 };
const OFF = { on: false };

describe("HueLampAdapter against the mock bridge over HTTP", () => {
  it("learns the lamp at start, then blinks it: on with bri, off, at the bridge itself", async () => {
    const r = await rig();
    expect(r.bridge.requests[0]).toMatchObject({ method: "GET", path: `/api/${USER}/lights/1` });
    expect(r.status()).toMatchObject({ reachable: true, on: false, error: null });
    const seen: boolean[] = [];
    for (let i = 0; i < 6; i++) {
      r.bus.deliver("ddr/ctrl/hueLamp", { target: "hueLamp", payload: i % 2 === 0 ? "on" : "off" });
      await r.runFor(500);
      seen.push(r.lampOn());
    }
    expect(seen).toEqual([true, false, true, false, true, false]);
    expect(r.puts().map((p) => p.body)).toEqual([ON, OFF, ON, OFF, ON, OFF]);
    expect(r.bus.on(STATUS).map((s) => (s as HueLampStatus).on)).toEqual([
      false,
      true,
      false,
      true,
      false,
      true,
      false,
    ]);
    expect(r.bus.sent.filter((s) => s.topic === STATUS).every((s) => s.retain)).toBe(true);
  });

  it("ignores ctrl messages for other targets and payloads that fail the schema", async () => {
    const r = await rig();
    r.bus.deliver("ddr/ctrl/hueLamp", { target: "robotLed", payload: "on" });
    r.bus.deliver("ddr/ctrl/hueLamp", { target: "hueLamp", payload: "blink" });
    await r.runFor(1000);
    expect(r.puts()).toEqual([]);
  });

  it("coalesces a burst: one command in flight, then only the latest, never over 10 per second", async () => {
    const r = await rig({ strict: true });
    for (let i = 0; i < 200; i++) {
      r.lamp.command(i % 2 === 0);
      if (i % 10 === 9) await r.runFor(10); // 200 commands in 200 ms of clock time
    }
    r.lamp.command(true);
    await r.runFor(2000);
    const puts = r.puts();
    expect(puts.length).toBeLessThanOrEqual(4);
    expect(r.lampOn()).toBe(true);
    for (let i = 1; i < puts.length; i++)
      expect((puts[i]?.at ?? 0) - (puts[i - 1]?.at ?? 0)).toBeGreaterThanOrEqual(100);
    expect(r.status()).toMatchObject({ reachable: true, on: true, error: null });
  });

  it("on, off, on while the first on is in flight: the bridge hears one on, nothing more", async () => {
    const r = await rig();
    r.lamp.command(true);
    r.lamp.command(false);
    r.lamp.command(true);
    await r.runFor(1000);
    expect(r.puts().map((p) => p.body)).toEqual([ON]);
    expect(r.lampOn()).toBe(true);
  });

  it("a long fast blink is limited to 10 commands per second and ends in the last wanted state", async () => {
    const r = await rig({ strict: true });
    for (let i = 0; i < 100; i++) {
      r.lamp.command(i % 2 === 0);
      await r.runFor(20); // a blink every 20 ms: 50 per second
    }
    r.lamp.command(false);
    await r.runFor(1000);
    const puts = r.puts();
    expect(puts.length).toBeGreaterThanOrEqual(15);
    expect(puts.length).toBeLessThanOrEqual(22); // 2 s of blinking at 10/s, 0 to 2000 ms, and the last off
    for (let i = 1; i < puts.length; i++)
      expect((puts[i]?.at ?? 0) - (puts[i - 1]?.at ?? 0)).toBeGreaterThanOrEqual(100);
    expect(r.lampOn()).toBe(false);
    expect(r.log.messages("warn")).toEqual([]); // the strict bridge never had to say 429
  });

  it("backs off on HTTP 429 (250 ms, then 500 ms) and then lands the latest state", async () => {
    const r = await rig();
    r.bridge.model.inject({ kind: "status", status: 429 }, { kind: "status", status: 429 });
    r.lamp.command(true);
    await r.runFor(2000);
    const tries = r.bridge.requests.filter((q) => q.method === "PUT").map((q) => q.at);
    expect(tries).toEqual([0, 250, 750]);
    expect(r.lampOn()).toBe(true);
    expect(r.status()).toMatchObject({ reachable: true, on: true, error: null });
  });

  it("honours Retry-After on 429", async () => {
    const r = await rig();
    r.bridge.model.inject({ kind: "status", status: 429, retryAfterS: 2 });
    r.lamp.command(true);
    await r.runFor(3000);
    expect(r.bridge.requests.filter((q) => q.method === "PUT").map((q) => q.at)).toEqual([0, 2000]);
    expect(r.lampOn()).toBe(true);
  });

  it("retries a request that times out", async () => {
    const r = await rig();
    r.bridge.hangNext(1);
    r.lamp.command(true);
    await r.runFor(2999);
    expect(r.lampOn()).toBe(false);
    await r.runFor(2000); // the timeout at 3000, a retry 250 ms later
    expect(r.bridge.requests.filter((q) => q.method === "PUT").map((q) => q.at)).toEqual([0, 3250]);
    expect(r.lampOn()).toBe(true);
  });

  it("error 1 (unauthorized user): reported at start and on commands, retried slowly, the lamp untouched", async () => {
    const r = await rig({ username: "not-whitelisted" });
    expect(r.status().error).toMatch(/Hue error 1.*HUE_USERNAME/);
    for (let i = 0; i < 20; i++) {
      r.lamp.command(i % 2 === 0);
      await r.runFor(500);
    }
    expect(r.status()).toMatchObject({ reachable: true, on: null });
    expect(r.status().error).toMatch(/unauthorized user/);
    expect(r.puts().length).toBeLessThanOrEqual(6); // backoff 250, 500, … 5000 over 10 s, not 20 commands
    expect(r.lampOn()).toBe(false);
  });

  it("error 3 (no such light): reported naming HUE_LIGHT", async () => {
    const r = await rig({ light: "99" });
    expect(r.status().error).toMatch(/no light 99.*HUE_LIGHT/);
    r.lamp.command(true);
    await r.runFor(1000);
    expect(r.status().error).toMatch(/Hue error 3/);
  });

  it("error 7 on bri: the lamp still goes on, and later commands leave bri out", async () => {
    const r = await rig();
    r.bridge.model.inject({ kind: "hueError", type: 7, param: "bri" });
    r.lamp.command(true);
    await r.runFor(500);
    expect(r.lampOn()).toBe(true);
    r.lamp.command(false);
    await r.runFor(500);
    r.lamp.command(true);
    await r.runFor(500);
    expect(r.puts().map((p) => p.body)).toEqual([ON, OFF, { on: true }]);
    expect(r.status()).toMatchObject({ on: true, error: null });
    expect(r.log.messages("warn")).toContain("the bridge refuses our brightness; sending on/off only");
  });

  it("error 201 on bri: the next on goes without bri, the one after with it again", async () => {
    const r = await rig();
    r.bridge.model.inject({ kind: "hueError", type: 201, param: "bri" });
    for (const on of [true, false, true, false, true]) {
      r.lamp.command(on);
      await r.runFor(500);
    }
    expect(r.puts().map((p) => p.body)).toEqual([ON, OFF, { on: true }, OFF, ON]);
    expect(r.lampOn()).toBe(true);
  });

  it("error 201 with nothing applied (a bridge that judges bri first): resends on alone at once", async () => {
    const clock = new VirtualClock(0);
    const bodies: string[] = [];
    const server = http.createServer((req, res) => {
      let body = "";
      req.on("data", (c: Buffer) => (body += c.toString()));
      req.on("end", () => {
        bodies.push(body);
        res.setHeader("content-type", "application/json");
        if (req.method === "GET") return res.end('{"name":"x","state":{"on":false,"reachable":true}}');
        const parsed = JSON.parse(body) as { bri?: number };
        res.end(
          parsed.bri !== undefined
            ? '[{"error":{"type":201,"address":"/lights/1/state/bri","description":"parameter, bri, is not modifiable. Device is set to off."}}]'
            : '[{"success":{"/lights/1/state/on":true}}]',
        );
      });
    });
    await new Promise<void>((resolve) => server.listen(0, "127.0.0.1", resolve));
    try {
      const client = new HueRestClient({
        bridgeUrl: `http://127.0.0.1:${(server.address() as AddressInfo).port}`,
        username: USER,
        clock,
        timeoutMs: 3000,
      });
      const bus = new FakeBus();
      const lamp = new HueLampAdapter({
        bus,
        client,
        light: "1",
        brightness: 200,
        clock,
        logger: silentLogger,
      });
      await lamp.start();
      lamp.command(true);
      for (let i = 0; i < 200 && (bodies.length < 3 || client.pending > 0); i++) {
        await new Promise<void>((resolve) => setImmediate(resolve));
        if (client.pending === 0 && clock.nextAt() !== null) clock.advanceTo(clock.nextAt() ?? 0);
      }
      expect(bodies.slice(1)).toEqual(['{"on":true,"bri":200}', '{"on":true}']);
      expect(lamp.current).toMatchObject({ on: true, error: null });
      lamp.stop();
    } finally {
      server.closeAllConnections();
      await new Promise((resolve) => server.close(resolve));
    }
  });

  it("the bridge down then up: commands keep being taken, the lamp is reported unreachable once, then recovers with the latest", async () => {
    const r = await rig();
    r.lamp.command(true);
    await r.runFor(500);
    expect(r.lampOn()).toBe(true);
    await r.bridge.stop();
    // command() is synchronous (it only keeps the wanted state), so it cannot wait on the bridge; what this
    // checks is that commands keep being taken while the bridge is down and the latest one wins once it is up
    for (let i = 0; i < 20; i++) {
      r.lamp.command(i % 2 === 1); // off first
      await r.runFor(500);
    }
    expect(r.status()).toMatchObject({ reachable: false });
    expect(r.status().error).toMatch(/cannot reach the bridge \(ECONN(REFUSED|RESET)\)/);
    expect(r.log.messages("warn").filter((m) => m.startsWith("Hue lamp unreachable"))).toHaveLength(1);
    await r.bridge.start();
    r.lamp.command(false);
    await r.runFor(5500); // the longest backoff is 5 s
    expect(r.lampOn()).toBe(false);
    expect(r.status()).toMatchObject({ reachable: true, on: false, error: null });
    expect(r.log.messages("info")).toContain("Hue lamp reachable again");
  });

  it("stop() leaves no timer and no request behind, even mid-backoff", async () => {
    const r = await rig();
    await r.bridge.stop();
    r.lamp.command(true);
    await r.runFor(100);
    r.lamp.stop();
    expect(r.client.pending).toBe(0);
    expect(r.clock.pending()).toBe(0);
    r.lamp.command(false);
    expect(r.clock.pending()).toBe(0);
  });
});

describe("HueLampAdapter on a real broker", () => {
  it("consumes ctrlEvent(hueLamp) from ddr/ctrl/hueLamp and publishes its status retained", async () => {
    const account = { username: "svc", password: "a-long-service-password" };
    const broker = new MqttBroker({
      host: "127.0.0.1",
      port: 0,
      logger: silentLogger,
      credentials: [account],
    });
    const url = `mqtt://127.0.0.1:${await broker.start()}`;
    const clock = new VirtualClock(0);
    const bridge = new MockHueBridge({
      host: "127.0.0.1",
      port: 0,
      clock,
      logger: silentLogger,
      whitelist: [USER],
    });
    await bridge.start();
    const lampBus = new MqttBus({ url, clientId: "lamp", ...account, logger: silentLogger });
    const other = new MqttBus({ url, clientId: "blinker", ...account, logger: silentLogger });
    await lampBus.start();
    await other.start();
    const lamp = new HueLampAdapter({
      bus: lampBus,
      client: new HueRestClient({ bridgeUrl: bridge.url, username: USER, clock, timeoutMs: 3000 }),
      light: "1",
      brightness: 100,
      clock,
      logger: silentLogger,
    });
    try {
      await lamp.start();
      const statuses: HueLampStatus[] = [];
      await other.subscribe(STATUS, (s) => statuses.push(s));
      await other.publish(topics.ctrl("hueLamp"), { target: "hueLamp", payload: "on" });
      for (let i = 0; i < 500 && !statuses.some((s) => s.on === true); i++)
        await new Promise((r) => setTimeout(r, 5));
      expect(bridge.model.lights.get("1")?.state).toMatchObject({ on: true, bri: 100 });
      expect(statuses.at(-1)).toMatchObject({ reachable: true, on: true, error: null });
    } finally {
      lamp.stop();
      await lampBus.stop();
      await other.stop();
      await bridge.stop();
      await broker.stop();
    }
  });
});

import { spawn, type ChildProcess } from "node:child_process";
import { existsSync } from "node:fs";
import { mkdtemp, rm, writeFile } from "node:fs/promises";
import net from "node:net";
import os from "node:os";
import path from "node:path";
import type { MqttClient } from "mqtt";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import {
  browserMqtt,
  closed,
  connectMqtt,
  startConsoleSystem,
  upgradeStatus,
  type ConsoleSystem,
} from "./harness.js";

const MOSQUITTO = "/usr/sbin/mosquitto";

/** A port free a moment ago: bind 0, read it, close (Mosquitto cannot be told to pick one itself). */
function freePort(): Promise<number> {
  return new Promise((resolve, reject) => {
    const srv = net.createServer();
    srv.once("error", reject);
    srv.listen(0, "127.0.0.1", () => {
      const { port } = srv.address() as net.AddressInfo;
      srv.close(() => resolve(port));
    });
  });
}

interface Mosquitto {
  url: string;
  stop(): Promise<void>;
}

/** A real Mosquitto on a random port, anonymous clients allowed (this test is about the console's side). */
async function startMosquitto(): Promise<Mosquitto> {
  if (!existsSync(MOSQUITTO))
    throw new Error(`${MOSQUITTO} is missing: install it with apt-get install -y mosquitto`);
  const dir = await mkdtemp(path.join(os.tmpdir(), "ddr-mosquitto-"));
  const port = await freePort();
  const conf = path.join(dir, "mosquitto.conf");
  await writeFile(
    conf,
    [`listener ${port} 127.0.0.1`, "allow_anonymous true", "persistence false", "log_dest stderr"].join(
      "\n",
    ) + "\n",
  );
  const child: ChildProcess = spawn(MOSQUITTO, ["-c", conf], { stdio: ["ignore", "ignore", "pipe"] });
  let log = "";
  await new Promise<void>((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`mosquitto did not start in 15 s:\n${log}`)), 15_000);
    child.stderr?.on("data", (chunk: Buffer) => {
      log += chunk.toString();
      if (/mosquitto version \S+ running/.test(log)) {
        clearTimeout(timer);
        resolve();
      }
    });
    child.once("exit", (code) => {
      clearTimeout(timer);
      reject(new Error(`mosquitto exited with ${code}:\n${log}`));
    });
  });
  return {
    url: `mqtt://127.0.0.1:${port}`,
    stop: async () => {
      if (child.exitCode === null) {
        const gone = new Promise((resolve) => child.once("exit", resolve));
        child.kill("SIGTERM");
        await gone;
      }
      await rm(dir, { recursive: true, force: true });
    },
  };
}

interface Received {
  topic: string;
  text: string;
  retain: boolean;
}

/** Everything one MQTT client receives, in order, and a wait for a message (an event, generous timeout). */
class Inbox {
  readonly all: Received[] = [];
  private waiters: Array<() => void> = [];

  constructor(client: MqttClient) {
    client.on("message", (topic, payload, packet) => {
      this.all.push({ topic, text: payload.toString("utf8"), retain: packet.retain });
      for (const w of this.waiters) w();
    });
  }

  /** the payloads (parsed) received on `topic` */
  on(topic: string): unknown[] {
    return this.all.filter((m) => m.topic === topic).map((m) => JSON.parse(m.text) as unknown);
  }

  until(check: (all: Received[]) => boolean, what: string, ms = 10_000): Promise<void> {
    return new Promise((resolve, reject) => {
      const done = () => {
        if (!check(this.all)) return;
        clearTimeout(timer);
        this.waiters = this.waiters.filter((w) => w !== done);
        resolve();
      };
      const timer = setTimeout(() => {
        this.waiters = this.waiters.filter((w) => w !== done);
        reject(new Error(`${what}: not within ${ms} ms (got ${JSON.stringify(this.all).slice(0, 500)})`));
      }, ms);
      this.waiters.push(done);
      done();
    });
  }
}

const hasText = (needle: string) => (all: Received[]) => all.some((m) => m.text.includes(needle));

/** Resolves when the client's connection closes; fails, naming `what`, if it stays open 10 s. */
function closesWithin(client: MqttClient, what: string): Promise<void> {
  let timer: NodeJS.Timeout | undefined;
  const late = new Promise<never>((_, reject) => {
    timer = setTimeout(() => reject(new Error(`${what}: still open after 10 s`)), 10_000);
  });
  return Promise.race([closed(client), late]).finally(() => clearTimeout(timer));
}

/**
 * Issue 7: the console on an external broker (Mosquitto) still gives logged-in browsers their live view at
 * /mqtt, through its one-way bridge, with the embedded broker's security.
 */
describe("the browsers' live view when the broker is external (Mosquitto)", () => {
  let mosquitto: Mosquitto;
  let t: ConsoleSystem;
  /** a device of the house on Mosquitto: publishes what the cleaner and the sim would */
  let publisher: MqttClient;
  /** everything that reaches Mosquitto */
  let watcher: Inbox;
  const clients: MqttClient[] = [];
  const keep = (c: MqttClient) => {
    clients.push(c);
    return c;
  };
  const state = (seq: number) => JSON.stringify({ robot: "ddr", phase: "cleaning", seq });

  beforeAll(async () => {
    mosquitto = await startMosquitto();
    publisher = keep(await connectMqtt(mosquitto.url, { clientId: "house" }));
    const watching = keep(await connectMqtt(mosquitto.url, { clientId: "watcher" }));
    watcher = new Inbox(watching);
    await watching.subscribeAsync("#", { qos: 1 });
    // retained before the console exists: the bridge gets it when it subscribes
    await publisher.publishAsync("ddr/ddr/state", state(0), { qos: 1, retain: true });
    await publisher.publishAsync("ddr/ddr/log", JSON.stringify({ text: "old news" }), { qos: 1 });
    t = await startConsoleSystem({ roles: ["console", "devices"], mqttUrl: mosquitto.url });
  });
  afterAll(async () => {
    for (const c of clients) c.end(true);
    await t?.stop();
    await mosquitto?.stop();
  });

  it("refuses a WebSocket without a valid session (401), as the embedded broker does", async () => {
    expect(await upgradeStatus(t.wsUrl, { origin: t.url })).toBe(401);
    const api = await t.login();
    const cookie = api.cookieHeader();
    expect(await upgradeStatus(t.wsUrl, { cookie, origin: "http://evil.example" })).toBe(401);
    expect(await upgradeStatus(t.wsUrl, { cookie, origin: t.url })).toBe(101);
  });

  it("gives a browser the retained state and the devices' retained readings, not old log lines", async () => {
    const browser = keep(await browserMqtt(t, await t.login()));
    const inbox = new Inbox(browser);
    await browser.subscribeAsync(["ddr/+/state", "ddr/+/log", "ddr/sensors/+"]);
    await inbox.until(
      (all) =>
        all.some((m) => m.topic === "ddr/ddr/state") && all.some((m) => m.topic.endsWith("/thermometer")),
      "the retained state and thermometer",
    );
    expect(inbox.all.find((m) => m.topic === "ddr/ddr/state")).toEqual({
      topic: "ddr/ddr/state",
      text: state(0),
      retain: true,
    });
    const reading = inbox.on("ddr/sensors/thermometer")[0] as { origin: string; value: number };
    expect(reading.origin).toBe("thermometer"); // published by this system's devices role, via Mosquitto
    expect(inbox.on("ddr/ddr/log")).toEqual([]); // a log line is an event: not replayed to late browsers
  });

  it("passes live updates on in order, and a later browser gets the latest state as retained", async () => {
    const first = keep(await browserMqtt(t, await t.login()));
    const inbox = new Inbox(first);
    await first.subscribeAsync(["ddr/+/state", "ddr/+/log"]);
    await inbox.until(hasText('"seq":0'), "the retained state");
    const sent: string[] = [];
    const publishes: Array<Promise<unknown>> = [];
    for (let seq = 1; seq <= 60; seq++) {
      const [topic, text] =
        seq % 3 === 0
          ? ["ddr/ddr/log", JSON.stringify({ text: `line ${seq}` })]
          : ["ddr/ddr/state", state(seq)];
      sent.push(`${topic} ${text}`);
      // a retained state published now reaches the console with RETAIN 0 (MQTT 3.1.1 §3.3.1.3)
      publishes.push(publisher.publishAsync(topic, text, { qos: 1, retain: topic.endsWith("/state") }));
    }
    await Promise.all(publishes);
    await inbox.until(hasText('"seq":59'), "the last live state");
    await inbox.until(hasText("line 60"), "the last live log line");
    const live = inbox.all.slice(1).map((m) => `${m.topic} ${m.text}`);
    expect(live).toEqual(sent);

    const later = keep(await browserMqtt(t, await t.login()));
    const laterInbox = new Inbox(later);
    await later.subscribeAsync("ddr/ddr/state");
    await laterInbox.until((all) => all.length > 0, "the retained state for a later browser");
    expect(laterInbox.all).toEqual([{ topic: "ddr/ddr/state", text: state(59), retain: true }]);
  });

  it("passes a topic matching two browser filters on once (a robot named sensors)", async () => {
    const browser = keep(await browserMqtt(t, await t.login()));
    const inbox = new Inbox(browser);
    await browser.subscribeAsync("ddr/+/state");
    await inbox.until((all) => all.length > 0, "the retained state"); // ddr/ddr/state
    await publisher.publishAsync("ddr/sensors/state", JSON.stringify({ robot: "sensors" }), { qos: 1 });
    await publisher.publishAsync("ddr/ddr/state", state(500), { qos: 1, retain: true });
    await inbox.until(hasText('"seq":500'), "the marker state");
    expect(inbox.on("ddr/sensors/state")).toEqual([{ robot: "sensors" }]);
  });

  it("refuses filters outside the browser list", async () => {
    const browser = keep(await browserMqtt(t, await t.login()));
    // SUBACK 0x80 (MQTT 3.1.1 §3.9.3) for each of these
    for (const refused of ["#", "ddr/#", "+/+/+", "ddr/ddr/move", "ddr/+/cmd", "ddr/ddr/settings", "$SYS/#"])
      await expect(browser.subscribeAsync(refused), refused).rejects.toThrow(/Subscribe error/);
    expect((await browser.subscribeAsync("ddr/ddr/sim")).map((g) => g.qos)).toEqual([0]);
  });

  it("never lets a browser publish: not to Mosquitto, not to the other browsers", async () => {
    const other = keep(await browserMqtt(t, await t.login()));
    const otherInbox = new Inbox(other);
    await other.subscribeAsync("ddr/+/state");
    const browser = await browserMqtt(t, await t.login());
    const gone = closesWithin(browser, "the browser that published");
    browser.publish("ddr/ddr/move", JSON.stringify({ move: "w", ms: 500, seq: 1, forged: true }), { qos: 1 });
    browser.publish("ddr/ddr/state", JSON.stringify({ robot: "ddr", forged: true }), { qos: 1 });
    await gone; // the local broker closes a client whose publish it refuses, after dropping the message
    // A marker from the house after it: once it has arrived, anything sent before it would have too.
    await publisher.publishAsync("ddr/ddr/state", state(1000), { qos: 1, retain: true });
    await watcher.until(hasText('"seq":1000'), "the marker on Mosquitto");
    await otherInbox.until(hasText('"seq":1000'), "the marker at the other browser");
    expect(watcher.all.filter((m) => m.text.includes("forged"))).toEqual([]);
    expect(watcher.all.filter((m) => m.topic === "ddr/ddr/move")).toEqual([]);
    expect(otherInbox.all.filter((m) => m.text.includes("forged"))).toEqual([]);
  });

  it("does not pass on a payload over the embedded broker's limit (64 KiB)", async () => {
    const browser = keep(await browserMqtt(t, await t.login()));
    const inbox = new Inbox(browser);
    await browser.subscribeAsync("ddr/+/sim");
    const big = JSON.stringify({ robot: "ddr", pad: "x".repeat(70 * 1024) });
    await publisher.publishAsync("ddr/ddr/sim", big, { qos: 1 });
    await publisher.publishAsync("ddr/ddr/sim", JSON.stringify({ robot: "ddr", marker: 1 }), { qos: 1 });
    await inbox.until(hasText('"marker":1'), "the small snapshot after the big one");
    expect(inbox.all.map((m) => m.text.length)).toEqual([JSON.stringify({ robot: "ddr", marker: 1 }).length]);
  });

  it("closes the session's sockets at logout, and its cookie opens no new one", async () => {
    const api = await t.login();
    const cookie = api.cookieHeader();
    const a = keep(await browserMqtt(t, api));
    const b = keep(await browserMqtt(t, api));
    const bystander = keep(await browserMqtt(t, await t.login()));
    const both = Promise.all([closesWithin(a, "socket a"), closesWithin(b, "socket b")]);
    expect((await api.request("POST", "/api/logout")).status).toBeLessThan(300);
    await both;
    expect(bystander.connected).toBe(true); // another session's socket stays open
    expect(await upgradeStatus(t.wsUrl, { cookie, origin: t.url })).toBe(401);
  });

  it("passes on nothing about a robot that is not one of ROBOTS, nor lets a browser subscribe to one", async () => {
    const browser = keep(await browserMqtt(t, await t.login()));
    const inbox = new Inbox(browser);
    await browser.subscribeAsync(["ddr/+/state"]);
    await expect(browser.subscribeAsync("ddr/made-up/state")).rejects.toThrow(/Subscribe error/);
    const madeUp = JSON.stringify({ robot: "made-up", phase: "cleaning", seq: 900 });
    await publisher.publishAsync("ddr/made-up/state", madeUp, { qos: 1, retain: true });
    // the marker after it, from the same publisher on the same subscription: in order behind it (last of
    // these tests: the bridge keeps the marker as ddr's retained state)
    await publisher.publishAsync("ddr/ddr/state", state(901), { qos: 1 });
    await inbox.until(hasText('"seq":901'), "the marker");
    // before, the bridge passed the made-up robot's state on, and kept it retained for every later browser
    expect(inbox.all.filter((m) => m.topic === "ddr/made-up/state")).toEqual([]);
  });
});

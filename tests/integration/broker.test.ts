import http from "node:http";
import type { AddressInfo } from "node:net";
import mqtt, { type MqttClient } from "mqtt";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { MqttBroker } from "../../server/broker/MqttBroker.js";
import { silentLogger } from "../../shared/logger.js";
import { eventually } from "../helpers/eventually.js";

const account = { username: "svc", password: "a-long-service-password" };

function connect(url: string, opts: mqtt.IClientOptions = {}): Promise<MqttClient> {
  return new Promise((resolve, reject) => {
    const c = mqtt.connect(url, { protocolVersion: 4, reconnectPeriod: 0, connectTimeout: 5000, ...opts });
    c.once("connect", () => resolve(c));
    const fail = (err: Error) => {
      c.end(true);
      reject(err);
    };
    c.once("error", fail);
    c.once("close", () => fail(new Error("connection closed before CONNACK")));
  });
}

/** The embedded broker over real TCP and a real WebSocket: who may connect, subscribe and publish. */
describe("MqttBroker", () => {
  let broker: MqttBroker;
  let server: http.Server;
  let tcpUrl: string;
  let wsUrl: string;
  const clients: MqttClient[] = [];

  beforeAll(async () => {
    broker = new MqttBroker({
      host: "127.0.0.1",
      port: 0,
      logger: silentLogger,
      credentials: [account],
      maxPayloadBytes: 1024,
    });
    tcpUrl = `mqtt://127.0.0.1:${await broker.start()}`;
    server = http.createServer();
    // Stand-in for the console's session check: the upgrade carries cookie "sid=good" or is refused.
    broker.attachWebSocket(server, "/mqtt", (req) =>
      Promise.resolve(req.headers.cookie === "sid=good" ? { user: "alice", sessionId: "s1" } : null),
    );
    await new Promise<void>((resolve) => server.listen(0, "127.0.0.1", resolve));
    wsUrl = `ws://127.0.0.1:${(server.address() as AddressInfo).port}/mqtt`;
  });

  afterAll(async () => {
    for (const c of clients) await c.endAsync(true);
    await broker.stop();
    server.closeAllConnections();
    await new Promise((resolve) => server.close(resolve));
  });

  it("refuses anonymous and wrong-password clients over TCP", async () => {
    await expect(connect(tcpUrl)).rejects.toThrow(/Not authorized|Bad username/i);
    await expect(connect(tcpUrl, { username: "svc", password: "wrong" })).rejects.toThrow(
      /Bad username or password/i,
    );
    const ok = await connect(tcpUrl, account);
    clients.push(ok);
    expect(ok.connected).toBe(true);
  });

  it("refuses a WebSocket without a session", async () => {
    await expect(connect(wsUrl, { wsOptions: { headers: { cookie: "sid=bad" } } })).rejects.toThrow(
      /401|Unexpected server response|closed before CONNACK/,
    );
  });

  it("lets a logged-in browser subscribe to state but never to # or to moves", async () => {
    const browser = await connect(wsUrl, { wsOptions: { headers: { cookie: "sid=good" } } });
    clients.push(browser);
    for (const allowed of ["ddr/ddr/state", "ddr/+/state", "ddr/sensors/thermometer"]) {
      const granted = await browser.subscribeAsync(allowed);
      expect(
        granted.map((g) => g.qos),
        allowed,
      ).toEqual([0]);
    }
    // SUBACK 0x80 (MQTT 3.1.1 §3.9.3): mqtt.js turns a refused filter into an error.
    for (const refused of ["#", "ddr/#", "ddr/ddr/move", "ddr/+/cmd", "$SYS/#"])
      await expect(browser.subscribeAsync(refused), refused).rejects.toThrow(/Subscribe error/);
  });

  it("never delivers a browser's publish: no move reaches the robot from a browser", async () => {
    const robot = await connect(tcpUrl, { ...account, clientId: "robot-side" });
    clients.push(robot);
    const got: string[] = [];
    robot.on("message", (topic) => got.push(topic));
    await robot.subscribeAsync("ddr/ddr/move", { qos: 1 });
    const browser = await connect(wsUrl, { wsOptions: { headers: { cookie: "sid=good" } } });
    // aedes closes a client whose publish is not authorised: the close proves the broker handled it.
    const closed = new Promise<void>((resolve) => browser.once("close", () => resolve()));
    browser.publish("ddr/ddr/move", JSON.stringify({ move: "w", ms: 300, seq: 1 }), { qos: 1 });
    await closed;
    const svc = await connect(tcpUrl, { ...account, clientId: "svc-2" });
    clients.push(svc);
    await svc.publishAsync("ddr/ddr/move", "marker", { qos: 1 });
    await new Promise<void>((resolve) => {
      const wait = () => (got.length > 0 ? resolve() : setTimeout(wait, 5));
      wait();
    });
    expect(got).toEqual(["ddr/ddr/move"]); // only the service's marker
    browser.end(true);
  });

  it("refuses an oversized payload from a service", async () => {
    const svc = await connect(tcpUrl, { ...account, clientId: "svc-big" });
    const listener = await connect(tcpUrl, { ...account, clientId: "listener" });
    clients.push(listener);
    const got: number[] = [];
    listener.on("message", (_t, payload) => got.push(payload.length));
    await listener.subscribeAsync("ddr/sensors/thermometer", { qos: 1 });
    const closed = new Promise<void>((resolve) => svc.once("close", () => resolve()));
    svc.publish("ddr/sensors/thermometer", Buffer.alloc(2048, 0x20), { qos: 1 });
    await closed; // refused publishes end the connection, after the broker has dropped the message
    const small = await connect(tcpUrl, { ...account, clientId: "svc-small" });
    clients.push(small);
    await small.publishAsync("ddr/sensors/thermometer", "ok", { qos: 1 });
    await new Promise<void>((resolve) => {
      const wait = () => (got.length > 0 ? resolve() : setTimeout(wait, 5));
      wait();
    });
    expect(got).toEqual([2]);
    svc.end(true);
  });

  // aedes' memory store kept an (empty) outgoing queue for every client id that ever sent a PUBACK, for good:
  // the console's browsers take a new random id at each connection, so each page load left one behind.
  it("keeps no outgoing queue for clean-session clients; a persistent session still gets what it missed", async () => {
    const store = (
      broker as unknown as { aedes: { persistence: { asyncPersistence: Record<string, unknown> } } }
    ).aedes.persistence.asyncPersistence;
    const real = store.outgoingClearMessageId as (...args: unknown[]) => Promise<unknown>;
    const touched: string[] = [];
    store.outgoingClearMessageId = (client: { id: string }, ...rest: unknown[]) => {
      touched.push(client.id);
      return real.call(store, client, ...rest);
    };
    try {
      const svc = await connect(tcpUrl, { ...account, clientId: "retainer" });
      await svc.publishAsync("ddr/ddr/state", "{}", { qos: 1, retain: true });
      for (let i = 0; i < 20; i++) {
        const c = await connect(tcpUrl, { ...account, clientId: `clean-${i}` });
        const retained = new Promise((resolve) => c.once("message", resolve));
        await c.subscribeAsync("ddr/+/state", { qos: 1 }); // the retained copy comes at QoS 1: a PUBACK
        await retained;
        await c.endAsync();
      }
      expect(touched.filter((id) => id.startsWith("clean-"))).toEqual([]);

      const away = await connect(tcpUrl, { ...account, clientId: "persistent", clean: false });
      await away.subscribeAsync("ddr/+/log", { qos: 1 });
      await away.endAsync();
      await svc.publishAsync("ddr/ddr/log", "missed", { qos: 1 });
      const back = await connect(tcpUrl, { ...account, clientId: "persistent", clean: false });
      const missed = await new Promise<string>((resolve) =>
        back.on("message", (topic, payload) => topic === "ddr/ddr/log" && resolve(payload.toString())),
      );
      expect(missed).toBe("missed");
      await eventually(
        () => touched.includes("persistent"),
        "the persistent session's PUBACK cleared in the store",
      );
      await back.endAsync();
      await svc.endAsync();
    } finally {
      store.outgoingClearMessageId = real;
    }
  });
});

import { randomBytes } from "node:crypto";
import { afterEach, describe, expect, it } from "vitest";
import { MqttBroker } from "../../../server/broker/MqttBroker.js";
import { mkdtemp, rm } from "node:fs/promises";
import os from "node:os";
import path from "node:path";
import { BrokerUnreachableError, MqttBus, OFFLINE_QUEUE_MAX } from "../../../server/mqtt/MqttBus.js";
import type { System } from "../../../server/system.js";
import { startOnExternalBroker } from "./faultSupport.js";
import { silentLogger } from "../../../shared/logger.js";
import { topics } from "../../../shared/topics.js";
import { eventually } from "../../helpers/eventually.js";

/**
 * An external broker down for a long while: what a component publishes meanwhile must not pile up in its
 * process (mqtt.js keeps every publish made while the link is down and sends the backlog on reconnect).
 * Retained messages come back with their latest value, QoS 0 readings are left out, QoS 1 messages are
 * kept up to OFFLINE_QUEUE_MAX.
 */
describe("fault: the broker is unreachable for a long while", () => {
  const buses: MqttBus[] = [];
  let broker: MqttBroker | undefined;
  let system: System | undefined;
  let root: string | undefined;
  afterEach(async () => {
    for (const b of buses.splice(0)) await b.stop();
    await system?.stop();
    await broker?.stop();
    if (root) await rm(root, { recursive: true, force: true });
    broker = system = root = undefined;
  });

  it("keeps no backlog of readings or retained states, and the latest retained value comes back", async () => {
    const account = { username: "outage-test", password: randomBytes(18).toString("base64url") };
    broker = new MqttBroker({ host: "127.0.0.1", port: 0, logger: silentLogger, credentials: [account] });
    const port = await broker.start();
    const connect = async (clientId: string) => {
      const bus = new MqttBus({
        url: `mqtt://127.0.0.1:${port}`,
        clientId,
        logger: silentLogger,
        ...account,
      });
      buses.push(bus);
      await bus.start();
      return bus;
    };
    const publisher = await connect("outage-publisher");
    await broker.stop();
    await eventually(() => !publisher.connected, "the publisher to notice the broker is gone");

    const logs: Array<Promise<void>> = [];
    for (let i = 0; i < 3 * OFFLINE_QUEUE_MAX; i++) {
      // before, each of these waited in mqtt.js until the broker came back: 9,000 messages held
      await publisher.publish(
        topics.sensor("thermometer"),
        { origin: "thermometer", value: 20 + (i % 10) / 10, ts: i },
        {
          qos: 0,
          retain: true,
        },
      );
      await publisher.publish(
        topics.sensor("clock"),
        { origin: "clock", value: "10:00:00", ts: i },
        { qos: 0, retain: true },
      );
      if (i < OFFLINE_QUEUE_MAX + 10)
        logs.push(publisher.publish(topics.log("ddr"), { ts: i, level: "info", message: `line ${i}` }));
    }
    // a command is worth sending only now: refused, never queued
    await expect(
      publisher.publish(topics.cmd("ddr"), { cmd: "start", id: "late", user: "x" }, { live: true }),
    ).rejects.toThrow(BrokerUnreachableError);
    // QoS 1 messages past the cap are left out at once; those kept wait for the broker
    const settled = await Promise.race([
      Promise.all(logs.slice(OFFLINE_QUEUE_MAX)).then(() => "left out"),
      new Promise((resolve) => setImmediate(() => resolve("waiting"))),
    ]);
    expect(settled).toBe("left out");

    await broker.start(port);
    await eventually(() => publisher.connected, "the publisher back");
    await Promise.all(logs);
    const late = await connect("outage-late-subscriber");
    let reading: number | null = null;
    await late.subscribe(topics.sensor("thermometer"), (r) => (reading = r.value));
    // the last reading published during the outage, retained again once the link was back
    const last = 3 * OFFLINE_QUEUE_MAX - 1;
    await eventually(() => reading === 20 + (last % 10) / 10, "the latest reading retained");
  });

  it("a retained message published before the first connect goes out once connected", async () => {
    const account = { username: "outage-early", password: randomBytes(18).toString("base64url") };
    broker = new MqttBroker({ host: "127.0.0.1", port: 0, logger: silentLogger, credentials: [account] });
    const port = await broker.start();
    const url = `mqtt://127.0.0.1:${port}`;
    const early = new MqttBus({ url, clientId: "outage-early", logger: silentLogger, ...account });
    buses.push(early);
    const starting = early.start();
    await early.publish(
      topics.sensor("clock"),
      { origin: "clock", value: "11:11:11", ts: 1 },
      { retain: true },
    );
    await starting;
    const late = new MqttBus({ url, clientId: "outage-early-reader", logger: silentLogger, ...account });
    buses.push(late);
    await late.start();
    let clock: string | null = null;
    await late.subscribe(topics.sensor("clock"), (r) => (clock = r.value));
    await eventually(() => clock === "11:11:11", "the early retained reading");
  });

  it("a START pressed while the broker is down is answered 503 and never reaches the cleaner later", async () => {
    root = await mkdtemp(path.join(os.tmpdir(), "ddr-broker-outage-"));
    const started = await startOnExternalBroker(root);
    ({ broker, system } = started);
    const { port, driver, rec, api } = started;

    await driver.settle();
    const clients = broker.clientCount();
    await broker.stop();
    const refused = await api.json<{ error: string; accepted: boolean }>("POST", "/api/robots/ddr/start");
    // before, the START waited in the console's MQTT client and reached the cleaner once the broker was back,
    // long after the console had answered 504: the robot started unasked
    expect(refused.status).toBe(503);
    expect(refused.body.accepted).toBe(false);
    expect(refused.body.error).toContain("START was not sent");

    await broker.start(port);
    await eventually(() => (broker?.clientCount() ?? 0) >= clients, `${clients} clients back`);
    await driver.runFor(5000);
    expect(rec.state?.phase).toBe("idle");
    expect(rec.moves).toHaveLength(0);
  });
});

import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { MqttBroker } from "../../server/broker/MqttBroker.js";
import { MqttBus } from "../../server/mqtt/MqttBus.js";
import { silentLogger } from "../../shared/logger.js";
import type { Presence } from "../../shared/messages.js";
import { topicFilter } from "../../shared/topicTable.js";
import { topics } from "../../shared/topics.js";
import { eventually } from "../helpers/eventually.js";

const account = { username: "observer", password: "a-long-observer-password" };

/**
 * Two handlers of one connection on the same filter, the second subscribed after a message was retained:
 * mqtt.js sends no second SUBSCRIBE for a filter it has, so the broker never sent the retained message again
 * and the late handler never heard it (a console started after the robot's process showed no presence).
 */
describe("a handler subscribed after a message was retained", () => {
  let broker: MqttBroker;
  let url: string;
  const buses: MqttBus[] = [];
  const bus = async (clientId: string) => {
    const b = new MqttBus({ url, clientId, ...account, logger: silentLogger });
    buses.push(b);
    await b.start();
    return b;
  };
  const presence = (component: "sim" | "robot", at: number): Presence => ({ component, online: true, at });

  beforeAll(async () => {
    broker = new MqttBroker({ host: "127.0.0.1", port: 0, logger: silentLogger, credentials: [account] });
    url = `mqtt://127.0.0.1:${await broker.start()}`;
  });
  afterAll(async () => {
    for (const b of buses) await b.stop();
    await broker.stop();
  });

  it("hears it, and the handlers that had it hear no copy; later messages reach each once", async () => {
    const publisher = await bus("publisher");
    await publisher.publish(topics.presence("ddr", "sim"), presence("sim", 1), { retain: true });
    const listener = await bus("listener");
    const first: string[] = [];
    const everything: string[] = [];
    const late: string[] = [];
    const say = (p: Presence, topic: string) => `${topic} ${p.at}`;
    await listener.subscribe(topicFilter("presence"), (p, topic) => first.push(say(p, topic)));
    await listener.subscribeUntyped("ddr/#", (_v, topic) => everything.push(topic));
    await eventually(() => first.length === 1 && everything.length === 1, "the retained presence, once each");

    await listener.subscribe(topicFilter("presence"), (p, topic) => late.push(say(p, topic)));
    await eventually(() => late.length === 1, "the late handler's retained presence");
    expect(late).toEqual(["ddr/ddr/presence/sim 1"]);

    // a live message after it: on one connection it comes after any copy of the retained one would have
    await publisher.publish(topics.presence("ddr", "robot"), presence("robot", 2));
    await eventually(() => first.length === 2 && late.length === 2, "the live presence");
    expect(first).toEqual(["ddr/ddr/presence/sim 1", "ddr/ddr/presence/robot 2"]);
    expect(late).toEqual(["ddr/ddr/presence/sim 1", "ddr/ddr/presence/robot 2"]);
    expect(everything).toEqual(["ddr/ddr/presence/sim", "ddr/ddr/presence/robot"]);
  });
});

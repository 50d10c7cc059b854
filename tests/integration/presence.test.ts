import type { Socket } from "node:net";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { MqttBroker } from "../../server/broker/MqttBroker.js";
import { SERVICE_PUBLISH, SERVICE_SUBSCRIBE } from "../../server/broker/serviceAccounts.js";
import { Presence } from "../../server/fleet/Presence.js";
import { MqttBus } from "../../server/mqtt/MqttBus.js";
import { InFlightCounter } from "../../server/InFlightCounter.js";
import { VirtualClock } from "../../shared/clock.js";
import { silentLogger } from "../../shared/logger.js";
import { type Presence as PresencePayload } from "../../shared/messages.js";
import { topicFilter } from "../../shared/topicTable.js";
import { RecordingLogger } from "../helpers/RecordingLogger.js";
import { eventually } from "../helpers/eventually.js";

const cleanerAccount = {
  username: "cleaner",
  password: "a-long-cleaner-password",
  publish: SERVICE_PUBLISH.cleaner,
  subscribe: SERVICE_SUBSCRIBE.cleaner,
};
const robotAccount = {
  username: "robot",
  password: "a-long-robot-password",
  publish: SERVICE_PUBLISH.robot,
  subscribe: SERVICE_SUBSCRIBE.robot,
};
const observerAccount = { username: "observer", password: "a-long-observer-password" };

/**
 * Presence over a real broker: the retained online message, the last will when a connection dies, the
 * online message again after the reconnect, offline on a clean stop, and the ACL on presence topics (a
 * will is a publish like any other: an account may not fake another role's presence with it).
 */
describe("presence and last will", () => {
  const clock = new VirtualClock(5000);
  const log = new RecordingLogger();
  const inFlight = new InFlightCounter();
  let broker: MqttBroker;
  let url: string;
  let observer: MqttBus;
  const heard: Array<{ topic: string; p: PresencePayload }> = [];
  const buses: MqttBus[] = [];

  const connect = async (
    clientId: string,
    account: { username: string; password: string },
    presence: Presence,
  ) => {
    const bus = new MqttBus({
      url,
      clientId,
      ...account,
      logger: silentLogger,
      inFlight,
      will: presence.will(),
    });
    buses.push(bus);
    await bus.start();
    return bus;
  };
  const last = (topic: string) => heard.filter((h) => h.topic === topic).at(-1)?.p;
  // A dead link, as a crashed process or a pulled cable leaves it: the socket goes without a DISCONNECT.
  const cut = (bus: MqttBus) => (bus as unknown as { client: { stream: Socket } }).client.stream.destroy();

  beforeAll(async () => {
    broker = new MqttBroker({
      host: "127.0.0.1",
      port: 0,
      logger: log,
      credentials: [cleanerAccount, robotAccount, observerAccount],
      inFlight: { counter: inFlight, tracked: (id) => id !== "marker" },
    });
    url = `mqtt://127.0.0.1:${await broker.start()}`;
  });
  afterAll(async () => {
    for (const bus of buses) await bus.stop();
    await broker.stop();
  });

  it("says online, retained, once started: a subscriber that comes later hears it", async () => {
    const presence = Presence.ofRobot("ddr2", "cleaner", clock);
    const bus = await connect("cleaner-1", cleanerAccount, presence);
    await presence.online(bus);
    observer = new MqttBus({ url, clientId: "observer", ...observerAccount, logger: silentLogger, inFlight });
    buses.push(observer);
    await observer.start();
    await observer.subscribe(topicFilter("presence"), (p, topic) => heard.push({ topic, p }));
    await eventually(() => last("ddr/ddr2/presence/cleaner") !== undefined, "the retained presence");
    expect(last("ddr/ddr2/presence/cleaner")).toEqual({ component: "cleaner", online: true, at: 5000 });
  });

  it("has the broker say offline (its will) when the link dies, and says online again once reconnected", async () => {
    const presence = Presence.ofRobot("ddr3", "cleaner", clock);
    const bus = await connect("cleaner-2", cleanerAccount, presence);
    clock.advance(1000);
    await presence.online(bus);
    const topic = "ddr/ddr3/presence/cleaner";
    await eventually(() => last(topic)?.online === true, "online");
    clock.advance(1000);
    cut(bus);
    await eventually(() => last(topic)?.online === false, "the will");
    // the will was made at connect time; it says when the component was last known to connect
    expect(last(topic)).toEqual({ component: "cleaner", online: false, at: 5000 });
    await eventually(() => last(topic)?.online === true, "online after the reconnect");
    expect(last(topic)?.at).toBe(7000);
    // The will went through the broker without its client counting it: it must not count as routed
    // either, or InFlightCounter.count() would stay off 0 for good and virtual time could never move again.
    // aedes counts a message routed just after delivering it: a marker from an uncounted client, once
    // heard, comes after every count of the messages before it.
    const markers: unknown[] = [];
    await observer.subscribeUntyped("test/marker", (m) => markers.push(m));
    const marker = new MqttBus({ url, clientId: "marker", ...observerAccount, logger: silentLogger });
    buses.push(marker);
    await marker.start();
    await marker.publishRaw("test/marker", JSON.stringify({ n: 1 }));
    await eventually(() => markers.length === 1, "the marker");
    expect(inFlight.routed).toBe(inFlight.published);
  });

  it("says offline on a clean stop, when the broker sends no will", async () => {
    const presence = Presence.ofRobot("ddr4", "blinker", clock);
    const bus = await connect("blinker-1", cleanerAccount, presence);
    await presence.online(bus);
    const topic = "ddr/ddr4/presence/blinker";
    await eventually(() => last(topic)?.online === true, "online");
    presence.offline(bus);
    await bus.stop();
    await eventually(() => last(topic)?.online === false, "offline");
    expect(heard.filter((h) => h.topic === topic).map((h) => h.p.online)).toEqual([true, false]);
  });

  it("refuses another role's presence, also as a will: the robot's account cannot say the cleaner is gone", async () => {
    const fake = Presence.ofRobot("ddr5", "cleaner", clock);
    const bus = await connect("robot-1", robotAccount, fake);
    const refusals = () =>
      log.messages("warn").filter((m) => m === "this account may not publish on this topic");
    const before = refusals().length;
    cut(bus);
    await eventually(() => refusals().length > before, "the broker refusing the will");
    // a marker round trip on the same broker after the refusal: the will never reached the observer
    const own = Presence.ofRobot("ddr5", "robot", clock);
    const robot = await connect("robot-2", robotAccount, own);
    await own.online(robot);
    await eventually(() => last("ddr/ddr5/presence/robot")?.online === true, "the robot's own presence");
    expect(last("ddr/ddr5/presence/cleaner")).toBeUndefined();
  });
});

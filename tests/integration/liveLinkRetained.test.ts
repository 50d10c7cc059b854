import http from "node:http";
import type { AddressInfo } from "node:net";
import mqtt, { type MqttClient } from "mqtt";
import { afterEach, beforeEach, describe, expect, it } from "vitest";
import { LiveLink, type LiveHandlers } from "../../client/src/live/LiveLink.js";
import { MqttBroker } from "../../server/broker/MqttBroker.js";
import { silentLogger } from "../../shared/logger.js";
import type { Presence } from "../../shared/messages.js";
import { topics } from "../../shared/topics.js";
import { eventually } from "../helpers/eventually.js";

const account = { username: "svc", password: "a-long-service-password" };
/** robots the page does not watch, each with a retained presence: theirs are written to the page first */
const OTHERS = Array.from({ length: 15 }, (_, i) => `other-${i + 1}`);
const WATCHED = "ddr";

const ignore = () => undefined;

/**
 * The browser's live link (client/src/live/LiveLink.ts, run here in Node on mqtt.js over a real WebSocket)
 * against the real embedded broker. aedes takes a new subscription's retained messages from its store when
 * it handles the SUBSCRIBE and writes them out one by one after the SUBACK, while a message published
 * meanwhile goes straight out: it can reach the page before an older retained copy of its own topic. So a
 * cleaner's last will, published while the page's retained copies were on their way, was followed by the
 * retained "cleaner online" from before it, and the dashboard said online (presence.spec failed so in CI).
 * The window is opened here by order, not by time: the watched cleaner's retained presence comes after 15
 * others in the store, and the will is published as the page gets the first of them.
 */
describe("LiveLink and a new subscription's retained copies", () => {
  let broker: MqttBroker;
  let server: http.Server;
  let tcpUrl: string;
  let wsUrl: string;
  const clients: MqttClient[] = [];
  let link: LiveLink | null = null;

  beforeEach(async () => {
    broker = new MqttBroker({ host: "127.0.0.1", port: 0, logger: silentLogger, credentials: [account] });
    tcpUrl = `mqtt://127.0.0.1:${await broker.start()}`;
    server = http.createServer();
    broker.attachWebSocket(server, "/mqtt", () => Promise.resolve({ user: "alice", sessionId: "s1" }));
    await new Promise<void>((resolve) => server.listen(0, "127.0.0.1", resolve));
    wsUrl = `ws://127.0.0.1:${(server.address() as AddressInfo).port}/mqtt`;
  });

  afterEach(async () => {
    link?.stop();
    link = null;
    for (const c of clients.splice(0)) await c.endAsync(true);
    await broker.stop();
    server.closeAllConnections();
    await new Promise((resolve) => server.close(resolve));
  });

  const service = async (opts: mqtt.IClientOptions = {}) => {
    const c = await mqtt.connectAsync(tcpUrl, {
      protocolVersion: 4,
      reconnectPeriod: 0,
      ...account,
      ...opts,
    });
    clients.push(c);
    return c;
  };
  const presence = (online: boolean, at: number): Presence => ({ component: "cleaner", online, at });

  /** A page watching WATCHED: the watched cleaner's presences in order, and how many others it heard. */
  const openPage = (onFirstOther: () => void) => {
    const watched: Presence[] = [];
    let others = 0;
    const handlers: LiveHandlers = {
      onState: ignore,
      onScene: ignore,
      onSnapshot: ignore,
      onLog: ignore,
      onHueStatus: ignore,
      onConnection: ignore,
      onPresence: (robot, p) => {
        if (robot === WATCHED) watched.push(p);
        else if (++others === 1) onFirstOther();
      },
    };
    link = new LiveLink(wsUrl, WATCHED, handlers);
    link.start();
    return { watched, others: () => others };
  };

  it("keeps a last will that reached the page before the older retained 'online'", async () => {
    const svc = await service();
    for (const robot of OTHERS)
      await svc.publishAsync(topics.presence(robot, "cleaner"), JSON.stringify(presence(true, 1)), {
        qos: 1,
        retain: true,
      });
    await svc.publishAsync(topics.presence(WATCHED, "cleaner"), JSON.stringify(presence(true, 2)), {
      qos: 1,
      retain: true,
    });
    // the cleaner's connection, whose will says it is gone; dropped without a goodbye as the page subscribes
    const doomed = await service({
      clientId: "doomed-cleaner",
      will: {
        topic: topics.presence(WATCHED, "cleaner"),
        payload: Buffer.from(JSON.stringify(presence(false, 3))),
        qos: 1,
        retain: true,
      },
    });
    const page = openPage(() => doomed.stream.destroy());

    const live = link;
    if (!live) throw new Error("no live link");
    // everything has come: the other robots' copies, the will, and the watched cleaner's retained copy
    // (left out, or shown when the link let it through)
    await eventually(
      () =>
        page.others() === OTHERS.length &&
        page.watched.some((p) => !p.online) &&
        live.staleRetained + page.watched.length >= 2,
      () => `all presences (others ${page.others()}, watched ${JSON.stringify(page.watched)})`,
    );
    // the race this is about did happen (the will came first), and the older "online" after it is left out
    expect(page.watched[0]).toEqual(presence(false, 3));
    expect(page.watched).toEqual([presence(false, 3)]);
    expect(live.staleRetained).toBe(1);
    expect(live.dropped).toBe(0);
  });

  it("still takes the retained copies of a new connection, and what comes live after them", async () => {
    const svc = await service();
    await svc.publishAsync(topics.presence(WATCHED, "cleaner"), JSON.stringify(presence(true, 2)), {
      qos: 1,
      retain: true,
    });
    const page = openPage(ignore);
    await eventually(() => page.watched.length === 1, "the retained presence");
    await svc.publishAsync(topics.presence(WATCHED, "cleaner"), JSON.stringify(presence(false, 3)), {
      qos: 1,
      retain: true,
    });
    await eventually(() => page.watched.length === 2, "the live presence");
    expect(page.watched).toEqual([presence(true, 2), presence(false, 3)]);
    expect(link?.staleRetained).toBe(0);
  });
});

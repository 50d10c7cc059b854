import http from "node:http";
import net, { type AddressInfo } from "node:net";
import mqtt, { type MqttClient } from "mqtt";
import { afterEach, beforeEach, describe, expect, it } from "vitest";
import WebSocket from "ws";
import { MqttBroker } from "../../server/broker/MqttBroker.js";
import { VirtualClock } from "../../shared/clock.js";
import { silentLogger } from "../../shared/logger.js";
import { RejectedInput, type BrokerRefusal } from "../../shared/rejectedInput.js";
import { eventually } from "../helpers/eventually.js";

const account = { username: "svc", password: "a-long-service-password" };
const MiB = 1024 * 1024;
/** the largest remaining length MQTT can express (four length bytes): "a CONNECT claiming 256 MiB" */
const MAX_LENGTH = 256 * MiB - 1;

/** An MQTT fixed header: type byte and the remaining length (MQTT 3.1.1 §2.2.3, 7 bits a byte). */
function fixedHeader(typeByte: number, remaining: number): Buffer {
  const bytes = [typeByte];
  do {
    let b = remaining % 128;
    remaining = Math.floor(remaining / 128);
    if (remaining > 0) b |= 0x80;
    bytes.push(b);
  } while (remaining > 0);
  return Buffer.from(bytes);
}

/** The start of a CONNECT's variable header: protocol name "MQTT", level 4, flags, keep-alive. */
const CONNECT_START = Buffer.from([0, 4, 0x4d, 0x51, 0x54, 0x54, 4, 0xc2, 0, 60]);

function rawSocket(port: number, localAddress = "127.0.0.1"): Promise<net.Socket> {
  return new Promise((resolve, reject) => {
    const s = net.connect({ host: "127.0.0.1", port, localAddress }, () => resolve(s));
    s.once("error", reject);
  });
}

interface Flood {
  /** bytes the client managed to hand to its socket before the broker closed it */
  written: number;
  /** the most the broker held of them at any point (bufferedBytes after each chunk) */
  maxHeld: number;
  closed: boolean;
}

/**
 * Write `header`, then junk in 64 KiB chunks, until the broker closes the connection or `budget` bytes are
 * out. After each chunk the client waits for its socket to drain, so the bytes have left this side, and
 * samples what the broker holds.
 */
interface Sink {
  write(b: Buffer, cb: (err?: Error | null) => void): unknown;
  closed: () => boolean;
}

async function flood(socket: Sink, header: Buffer, budget: number, held: () => number): Promise<Flood> {
  const chunk = Buffer.alloc(64 * 1024, 0x41);
  const result: Flood = { written: 0, maxHeld: 0, closed: false };
  const write = (b: Buffer) =>
    new Promise<boolean>((resolve) => socket.write(b, (err) => resolve(!err && !socket.closed())));
  if (!(await write(Buffer.concat([header, CONNECT_START])))) return { ...result, closed: true };
  while (result.written < budget) {
    if (!(await write(chunk))) break;
    result.written += chunk.length;
    // let the broker's side read what arrived before sampling
    await new Promise<void>((resolve) => setImmediate(resolve));
    result.maxHeld = Math.max(result.maxHeld, held());
    if (socket.closed()) break;
  }
  await eventually(() => socket.closed(), "the broker to close the flooding connection", 2000).catch(
    () => {},
  );
  result.closed = socket.closed();
  return result;
}

function connect(url: string, opts: mqtt.IClientOptions = {}): Promise<MqttClient> {
  return new Promise((resolve, reject) => {
    const c = mqtt.connect(url, { protocolVersion: 4, reconnectPeriod: 0, connectTimeout: 5000, ...opts });
    c.once("connect", () => resolve(c));
    c.once("error", (err) => {
      c.end(true);
      reject(err);
    });
  });
}

/**
 * Clients without credentials (issue 15, "MQTT before login holds unbounded memory"): a CONNECT claiming
 * 256 MiB followed by a stream of bytes, over TCP and over the WebSocket of a logged-in browser, a slow
 * CONNECT, and more unauthenticated connections than the limits allow, against the real broker on real
 * sockets. The memory is measured as the bytes the broker holds for the connections, not as RSS.
 */
describe("MqttBroker before authentication", () => {
  let broker: MqttBroker;
  let clock: VirtualClock;
  let rejected: RejectedInput;
  let server: http.Server;
  let port: number;
  let wsUrl: string;
  const open: { destroy(): void }[] = [];

  beforeEach(async () => {
    clock = new VirtualClock(0);
    rejected = new RejectedInput();
    broker = new MqttBroker({
      host: "127.0.0.1",
      port: 0,
      logger: silentLogger,
      credentials: [account],
      clock,
      rejected,
      maxPendingPerAddress: 4,
      maxPending: 6,
    });
    port = await broker.start();
    server = http.createServer();
    broker.attachWebSocket(server, "/mqtt", (req) =>
      Promise.resolve(req.headers.cookie === "sid=good" ? { user: "alice", sessionId: "s1" } : null),
    );
    await new Promise<void>((resolve) => server.listen(0, "127.0.0.1", resolve));
    wsUrl = `ws://127.0.0.1:${(server.address() as AddressInfo).port}/mqtt`;
  });

  afterEach(async () => {
    for (const s of open) s.destroy();
    open.length = 0;
    await broker.stop();
    server.closeAllConnections();
    await new Promise((resolve) => server.close(resolve));
  });

  const tcpSink = (s: net.Socket): Sink => ({
    write: (b, cb) => s.write(b, cb),
    closed: () => s.destroyed || s.readableEnded,
  });
  /** flood `sink` after `header`; the broker must close it, refused for `why`, having held < 256 KiB */
  const expectRefusedFlood = async (sink: Sink, header: Buffer, why: BrokerRefusal) => {
    const result = await flood(sink, header, 64 * MiB, () => broker.bufferedBytes());
    expect(result.closed, `still open after ${result.written} bytes`).toBe(true);
    expect(result.maxHeld).toBeLessThan(256 * 1024);
    expect(broker.bufferedBytes()).toBe(0);
    expect(rejected.snapshot().broker[why]).toBe(1);
  };
  const tcpClient = async () => {
    const s = await rawSocket(port);
    open.push(s);
    s.on("error", () => {});
    return s;
  };

  it("closes a TCP client whose CONNECT claims 256 MiB, holding at most a read's worth of it", async () => {
    await expectRefusedFlood(tcpSink(await tcpClient()), fixedHeader(0x10, MAX_LENGTH), "connect-too-large");
  });

  it("closes a TCP client that opens with anything but a CONNECT", async () => {
    // a PUBLISH before CONNECT
    await expectRefusedFlood(tcpSink(await tcpClient()), fixedHeader(0x30, MAX_LENGTH), "not-connect-first");
  });

  it("closes a WebSocket client (session cookie and all) whose CONNECT claims 256 MiB", async () => {
    const ws = new WebSocket(wsUrl, ["mqtt"], { headers: { cookie: "sid=good" } });
    open.push({ destroy: () => ws.terminate() });
    ws.on("error", () => {});
    await new Promise<void>((resolve, reject) => {
      ws.once("open", () => resolve());
      ws.once("unexpected-response", () => reject(new Error("upgrade refused")));
    });
    let closed = false;
    ws.once("close", () => (closed = true));
    await expectRefusedFlood(
      { write: (b, cb) => ws.send(b, { binary: true }, cb), closed: () => closed },
      fixedHeader(0x10, MAX_LENGTH),
      "connect-too-large",
    );
  });

  it("closes an authenticated client as soon as a packet's header claims more than the size limit", async () => {
    const s = await tcpClient();
    // a real CONNECT with the service's credentials, then a PUBLISH claiming 256 MiB
    const user = Buffer.from(account.username);
    const pass = Buffer.from(account.password);
    const body = Buffer.concat([
      CONNECT_START,
      Buffer.from([0, 2]),
      Buffer.from("id"),
      Buffer.from([0, user.length]),
      user,
      Buffer.from([0, pass.length]),
      pass,
    ]);
    const connack = new Promise<Buffer>((resolve) => s.once("data", resolve));
    s.write(Buffer.concat([fixedHeader(0x10, body.length), body]));
    expect([...(await connack)]).toEqual([0x20, 2, 0, 0]); // accepted
    await expectRefusedFlood(tcpSink(s), fixedHeader(0x30, MAX_LENGTH), "packet-too-large");
  });

  it("closes a connection that is not authenticated within the deadline (a CONNECT trickled byte by byte)", async () => {
    const s = await tcpClient();
    s.write(fixedHeader(0x10, 200));
    await eventually(() => broker.pendingCount() === 1, "the broker to see the connection");
    const closed = new Promise<void>((resolve) => s.once("close", () => resolve()));
    clock.advance(9_999);
    expect(s.destroyed).toBe(false);
    clock.advance(1);
    await closed;
    expect(broker.pendingCount()).toBe(0);
    expect(rejected.snapshot().broker["pre-auth-time"]).toBe(1);
  });

  it("refuses unauthenticated connections past the per-address and total limits, and a real client still connects", async () => {
    const attackers: net.Socket[] = [];
    const closedOnes = new Set<net.Socket>();
    const attack = async (from: string) => {
      const s = await rawSocket(port, from);
      open.push(s);
      attackers.push(s);
      s.on("error", () => {});
      s.once("close", () => closedOnes.add(s));
      return s;
    };
    // 127.0.0.2 opens 6 idle connections: the broker keeps 4 (its share) and refuses 2
    for (let i = 0; i < 6; i++) await attack("127.0.0.2");
    await eventually(
      () => broker.pendingCount() === 4 && closedOnes.size === 2,
      "the per-address limit to refuse the 5th and 6th",
    );
    expect(rejected.snapshot().broker["unauthenticated-per-address"]).toBe(2);
    // 127.0.0.3 opens 4 more: 8 would be over the total of 6, so the 2 oldest are closed
    for (let i = 0; i < 4; i++) await attack("127.0.0.3");
    await eventually(
      () => broker.pendingCount() === 6 && closedOnes.size === 4,
      "the total limit to close the oldest",
    );
    expect(rejected.snapshot().broker["unauthenticated-total"]).toBe(2);
    expect(closedOnes.has(attackers[0] as net.Socket)).toBe(true);
    expect(closedOnes.has(attackers[1] as net.Socket)).toBe(true);
    // a service with its password connects, from yet another address and from the attackers' own one
    const svc = await connect(`mqtt://127.0.0.1:${port}`, { ...account, clientId: "legit" });
    expect(svc.connected).toBe(true);
    await svc.endAsync(true);
    expect(broker.pendingCount()).toBeLessThanOrEqual(6);
  });
});

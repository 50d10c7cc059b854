import { timingSafeEqual } from "node:crypto";
import type { IncomingMessage, Server as HttpServer } from "node:http";
import net from "node:net";
import type { Duplex } from "node:stream";
import { Aedes, type Client } from "aedes";
import { WebSocketServer, createWebSocketStream, type WebSocket } from "ws";
import { RealClock, type Clock } from "../../shared/clock.js";
import type { Logger } from "../../shared/logger.js";
import { rejectedInput, type BrokerRefusal, type RejectedInput } from "../../shared/rejectedInput.js";
import { BROWSER_SUBSCRIBE_FILTERS } from "../../shared/topics.js";
import { topicMatches } from "../mqtt/topicMatches.js";
import type { InFlightCounter } from "../InFlightCounter.js";
import { ConnectionGate } from "./ConnectionGate.js";
import { filterCovers } from "./filterCovers.js";
import { forgetCleanClients } from "./forgetCleanClients.js";
import { unknownRobot } from "./unknownRobot.js";

export interface Credential {
  username: string;
  password: string;
  /**
   * Topic filters this account may publish to (MQTT syntax); absent: any topic (the single account of
   * MQTT_USERNAME/MQTT_PASSWORD, tools in the same process). See serviceAccounts.ts.
   */
  publish?: readonly string[];
  /** Topic filters this account may subscribe to; absent: any (the same accounts as `publish`). */
  subscribe?: readonly string[];
}

export interface BrowserIdentity {
  user: string;
  sessionId: string;
}

export interface MqttBrokerOptions {
  host: string;
  port: number;
  /**
   * false: no TCP listener, only browsers over WebSocket, fed by `inject` (the console's browser bridge when
   * the broker is external, server/console/BrowserBridge.ts); default true
   */
  listen?: boolean;
  logger: Logger;
  /** accounts of services and devices (TCP clients); anonymous clients are refused */
  credentials: Credential[];
  /** largest PUBLISH payload accepted, bytes (default 64 KiB) */
  maxPayloadBytes?: number;
  /**
   * The robot ids (ROBOTS) a client may name in `ddr/{robot}/…`: a publish or subscription naming another is
   * refused (`unknownRobot`); absent: any (a broker of tests that make robots up)
   */
  robots?: readonly string[];
  /** most levels a topic or filter may have (default 8; ours have at most 4) */
  maxTopicLevels?: number;
  /** counts routing to and from the clients for which `tracked(clientId)` holds (see InFlightCounter) */
  inFlight?: { counter: InFlightCounter; tracked: (clientId: string) => boolean };
  /** the pre-authentication deadline runs on it (default the real clock) */
  clock?: Clock;
  /** where refusals are counted (default this process's registry, shown by /api/health) */
  rejected?: RejectedInput;
  /** a connection must be authenticated this long after it opened, ms (default 10 s) */
  preAuthMs?: number;
  /** unauthenticated connections one address may hold at once (default 16) */
  maxPendingPerAddress?: number;
  /** unauthenticated connections in all; past it the oldest is closed (default 256) */
  maxPending?: number;
}

/** MQTT 3.1.1 §3.2.2.3 CONNACK return codes */
const BAD_USERNAME_OR_PASSWORD = 4;
const NOT_AUTHORIZED = 5;

/**
 * The embedded broker (aedes): TCP for services and devices, WebSocket at /mqtt for browsers.
 * Browsers are authenticated by their console session on the HTTP upgrade, may subscribe only to the
 * read-only filters of shared/topics.ts, and may never publish: no move can reach the robot from a browser.
 */
export class MqttBroker {
  private aedes: Aedes | null = null;
  private tcp: net.Server | null = null;
  private wss: WebSocketServer | null = null;
  private readonly browsers = new WeakMap<IncomingMessage, BrowserIdentity>();
  private readonly sockets = new Map<string, Set<WebSocket>>();
  /** the account each service client logged in with */
  private readonly accounts = new WeakMap<Client, Credential>();
  private readonly maxPayload: number;
  /** last wills being published: routed by the broker, but never sent (so never counted) by their client */
  private readonly wills = new WeakSet<object>();
  private boundPort = 0;
  private readonly gate: ConnectionGate;
  /** client ids that connected with a persistent session (services only: browsers are refused one) */
  private readonly persistentIds = new Set<string>();
  /** the robots of `ddr/{robot}/…` (null: any) */
  private readonly robots: ReadonlySet<string> | null;

  constructor(private readonly opts: MqttBrokerOptions) {
    this.maxPayload = opts.maxPayloadBytes ?? 64 * 1024;
    this.robots = opts.robots ? new Set(opts.robots) : null;
    // A packet is its payload plus a topic (ours have at most 8 short levels) and a few header bytes; a
    // CONNECT carries ids, credentials and a last will of at most one payload.
    const envelope = 4096;
    this.gate = new ConnectionGate({
      clock: opts.clock ?? new RealClock(1),
      logger: opts.logger,
      rejected: opts.rejected ?? rejectedInput,
      limits: {
        maxConnectBytes: this.maxPayload + envelope,
        maxPacketBytes: this.maxPayload + envelope,
        maxPreAuthBytes: 2 * (this.maxPayload + envelope),
      },
      preAuthMs: opts.preAuthMs ?? 10_000,
      maxPendingPerAddress: opts.maxPendingPerAddress ?? 16,
      maxPending: opts.maxPending ?? 256,
    });
  }

  get port(): number {
    return this.boundPort;
  }

  /** Listen on `port` (default the configured one); resolves with the bound port. */
  async start(port = this.opts.port): Promise<number> {
    const log = this.opts.logger;
    const aedes = await Aedes.createBroker({
      authenticate: (client, username, password, done) => this.authenticate(client, username, password, done),
      maxTopicLevels: this.opts.maxTopicLevels ?? 8,
      // A refused publish makes aedes drop the message and close the client (MQTT 3.1.1 §3.3.5).
      authorizePublish: (client, packet, done) => {
        const refuse = (why: string, counted: BrokerRefusal = "publish-denied") => {
          log.warn({ client: client?.id ?? null, topic: packet.topic.slice(0, 100) }, why);
          this.gate.count(counted);
          done(new Error(why));
        };
        if (client && this.browserOf(client)) return refuse("browsers may not publish");
        if (packet.payload.length > this.maxPayload)
          return refuse(
            `payload of ${packet.payload.length} bytes exceeds ${this.maxPayload}`,
            "packet-too-large",
          );
        if (packet.topic.startsWith("$")) return refuse("$-topics are the broker's");
        const stranger = this.strangerIn(packet.topic);
        if (stranger) return refuse(stranger, "unknown-robot");
        const allowed = client ? this.accounts.get(client)?.publish : undefined;
        if (client && allowed && !allowed.some((f) => topicMatches(f, packet.topic)))
          return refuse("this account may not publish on this topic");
        // aedes asks here for a last will too, once the client is closed: the client never counted it.
        if (client?.closed) this.wills.add(packet);
        done(null);
      },
      authorizeSubscribe: (client, sub, done) => {
        const stranger = this.strangerIn(sub.topic);
        if (stranger) {
          log.warn({ client: client.id, topic: sub.topic.slice(0, 100) }, stranger);
          this.gate.count("unknown-robot");
          return done(null, null);
        }
        const readable = this.browserOf(client)
          ? BROWSER_SUBSCRIBE_FILTERS
          : this.accounts.get(client)?.subscribe;
        if (!readable) return done(null, sub);
        const allowed = readable.some((f) => filterCovers(f, sub.topic));
        if (!allowed) {
          log.warn({ client: client.id, topic: sub.topic.slice(0, 100) }, "refused a subscription");
          this.gate.count("subscribe-denied");
        }
        // A null subscription makes aedes answer SUBACK 0x80 (failure) for this filter (§3.9.3).
        done(null, allowed ? sub : null);
      },
      authorizeForward: (client, packet) => {
        const t = this.opts.inFlight;
        // a broker being shut down by restart() delivers to nobody that will read it: not counted
        if (t && this.aedes === aedes && t.tracked(client.id)) t.counter.delivered++;
        return packet;
      },
    });
    forgetCleanClients(aedes, (id) => this.persistentIds.has(id));
    const t = this.opts.inFlight;
    if (t)
      aedes.on("publish", (packet, client) => {
        if (client && this.aedes === aedes && t.tracked(client.id) && !this.wills.has(packet))
          t.counter.routed++;
      });
    this.aedes = aedes;
    aedes.on("clientError", (client, err) =>
      log.debug({ client: client.id, err: err.message }, "client error"),
    );
    if (this.opts.listen === false) {
      log.info("mqtt broker for browsers only (no TCP listener)");
      return 0;
    }
    const tcp = net.createServer((socket) => {
      socket.setNoDelay(true); // commands and events are small; never hold them back for Nagle
      if (!this.gate.admit(socket, socket.remoteAddress)) return;
      this.gate.track(socket, aedes.handle(socket));
    });
    this.tcp = tcp;
    await new Promise<void>((resolve, reject) => {
      tcp.once("error", reject);
      tcp.listen(port, this.opts.host, () => resolve());
    });
    this.boundPort = (tcp.address() as net.AddressInfo).port;
    log.info({ port: this.boundPort, host: this.opts.host }, "mqtt broker listening");
    return this.boundPort;
  }

  /**
   * Serve MQTT over WebSocket at `path` on the console's HTTP server. `identify` checks the upgrade request
   * (session cookie, Origin) and returns who it is, or null to refuse with 401.
   */
  attachWebSocket(
    server: HttpServer,
    path: string,
    identify: (req: IncomingMessage) => Promise<BrowserIdentity | null>,
  ): void {
    this.requireAedes(); // only a started broker takes browsers
    const wss = new WebSocketServer({ noServer: true, maxPayload: this.maxPayload + 1024 });
    this.wss = wss;
    server.on("upgrade", (req: IncomingMessage, socket: Duplex, head: Buffer) => {
      const url = new URL(req.url ?? "/", "http://localhost");
      if (url.pathname !== path) return; // another upgrade handler may want it
      identify(req)
        .then((who) => {
          if (!who) {
            socket.end("HTTP/1.1 401 Unauthorized\r\nConnection: close\r\nContent-Length: 0\r\n\r\n");
            return;
          }
          wss.handleUpgrade(req, socket, head, (ws) => {
            this.browsers.set(req, who);
            const set = this.sockets.get(who.sessionId) ?? new Set<WebSocket>();
            set.add(ws);
            this.sockets.set(who.sessionId, set);
            ws.on("close", () => {
              set.delete(ws);
              if (set.size === 0 && this.sockets.get(who.sessionId) === set)
                this.sockets.delete(who.sessionId);
            });
            const stream = createWebSocketStream(ws);
            stream.on("error", () => ws.terminate());
            // the same pre-authentication bounds as TCP: a session cookie is no licence to flood
            if (!this.gate.admit(stream, req.socket.remoteAddress)) return;
            this.gate.track(stream, this.requireAedes().handle(stream, req)); // the current one: restart() replaces it
          });
        })
        .catch((err: unknown) => {
          this.opts.logger.warn({ err: (err as Error).message }, "websocket upgrade failed");
          socket.destroy();
        });
    });
  }

  /**
   * Publish a message from inside this process (the browser bridge), refused as a client's publish would be
   * when it is over the payload limit or on a $-topic (the bridge drops other robots' itself). Resolves once aedes has routed it (order kept when
   * the caller waits for each).
   */
  inject(topic: string, payload: Buffer, retain: boolean): Promise<void> {
    const aedes = this.requireAedes();
    if (payload.length > this.maxPayload)
      return Promise.reject(new Error(`payload of ${payload.length} bytes exceeds ${this.maxPayload}`));
    if (topic.startsWith("$")) return Promise.reject(new Error("$-topics are the broker's"));
    return new Promise((resolve, reject) => {
      const packet = { cmd: "publish", topic, payload, qos: 0, retain, dup: false } as const;
      aedes.publish(packet, (err?: Error | null) => (err ? reject(err) : resolve()));
    });
  }

  /** MQTT connections open right now (services, devices, browsers) */
  clientCount(): number {
    return this.aedes?.connectedClients ?? 0;
  }

  /** connections open and not yet authenticated */
  pendingCount(): number {
    return this.gate.pendingCount();
  }

  /** bytes received from clients and not yet parsed into packets (ConnectionGate.bufferedBytes) */
  bufferedBytes(): number {
    return this.gate.bufferedBytes();
  }

  /** the console sessions that have MQTT-over-WebSocket connections open */
  sessionIds(): string[] {
    return [...this.sockets.keys()];
  }

  /** Close every MQTT-over-WebSocket connection opened by one console session (at logout). */
  closeSession(sessionId: string): number {
    const set = this.sockets.get(sessionId);
    if (!set) return 0;
    for (const ws of set) ws.close(1008, "logged out");
    this.sockets.delete(sessionId);
    return set.size;
  }

  /**
   * Cut every browser's MQTT-over-WebSocket connection and stop taking new ones. The console calls it
   * before closing its HTTP server: an upgraded socket is no longer the HTTP server's to close, and
   * `close()` would wait for it (about 80 s, until the browser's keep-alive gave up).
   */
  closeWebSockets(): void {
    for (const set of this.sockets.values()) for (const ws of set) ws.terminate();
    this.sockets.clear();
    this.wss?.close();
  }

  async stop(): Promise<void> {
    this.gate.stop();
    this.closeWebSockets();
    const tcp = this.tcp;
    const aedes = this.aedes;
    this.tcp = null;
    this.aedes = null;
    if (aedes) await new Promise<void>((resolve) => aedes.close(() => resolve()));
    if (tcp) await new Promise<void>((resolve) => tcp.close(() => resolve()));
  }

  /**
   * Crash and come back on the same port (fault tests): every connection is cut at once and aedes is
   * replaced by a fresh one, so sessions, subscriptions and retained messages are gone, as after a broker
   * restart without persistence. Clients must reconnect, resubscribe and republish what they retain. The
   * WebSocket endpoint stays attached and serves the new aedes. Resolves with the (same) port.
   */
  async restart(): Promise<number> {
    const port = this.boundPort;
    const tcp = this.tcp;
    const aedes = this.requireAedes();
    this.tcp = null;
    this.aedes = null;
    for (const set of this.sockets.values()) for (const ws of set) ws.terminate();
    this.sockets.clear();
    await new Promise<void>((resolve) => aedes.close(() => resolve()));
    if (tcp) await new Promise<void>((resolve) => tcp.close(() => resolve()));
    this.opts.logger.warn({ port }, "mqtt broker restarting");
    return this.start(port);
  }

  private authenticate(
    client: Client,
    username: string | undefined,
    password: Buffer | undefined,
    done: (error: (Error & { returnCode: number }) | null, success: boolean | null) => void,
  ): void {
    if (this.browserOf(client)) {
      // MQTT 3.1.1 §3.1.2.4: a session with CleanSession 0 outlives its connection, and the broker queues
      // every QoS 1 message its subscriptions match until it comes back, without limit (aedes has no
      // expiry). A browser's connection is tied to its console session and reads live state only, so it
      // gets no such session: one reconnecting under new client ids left a growing queue behind each.
      if (!client.clean) {
        this.gate.count("persistent-session");
        this.opts.logger.warn({ client: client.id }, "refused a browser's persistent MQTT session");
        return done(
          Object.assign(new Error("browsers connect with a clean session"), { returnCode: NOT_AUTHORIZED }),
          null,
        );
      }
      this.gate.authenticated(client.conn);
      return done(null, true);
    }
    const account =
      username !== undefined && password !== undefined
        ? this.opts.credentials.find((c) => c.username === username && safeEqual(c.password, password))
        : undefined;
    if (account) {
      if (!client.clean) this.persistentIds.add(client.id);
      this.accounts.set(client, account);
      this.gate.authenticated(client.conn);
      return done(null, true);
    }
    this.gate.count("bad-credentials");
    this.opts.logger.warn({ client: client.id, username: username ?? null }, "refused an MQTT client");
    const err = Object.assign(new Error("bad username or password"), {
      returnCode: username === undefined ? NOT_AUTHORIZED : BAD_USERNAME_OR_PASSWORD,
    });
    done(err, null);
  }

  /** Why a topic or filter is refused for the robot it names (not one of `robots`), or null. */
  private strangerIn(topic: string): string | null {
    const robot = this.robots ? unknownRobot(topic, this.robots) : null;
    return robot === null ? null : `robot ${robot.slice(0, 40)} is not one of this system's robots (ROBOTS)`;
  }

  private browserOf(client: Client): BrowserIdentity | undefined {
    const req = (client as unknown as { req?: IncomingMessage }).req;
    return req ? this.browsers.get(req) : undefined;
  }

  private requireAedes(): Aedes {
    if (!this.aedes) throw new Error("broker not started");
    return this.aedes;
  }
}

function safeEqual(expected: string, given: Buffer): boolean {
  const a = Buffer.from(expected, "utf8");
  return a.length === given.length && timingSafeEqual(a, given);
}

import mqtt, { type ISubscriptionMap, type MqttClient } from "mqtt";
import { z } from "zod";
import type { Logger } from "../../shared/logger.js";
import { rejectedInput, type RejectedInput } from "../../shared/rejectedInput.js";
import {
  topicSchemaOf,
  type Topic,
  type TopicInput,
  type TopicName,
  type TopicPayload,
} from "../../shared/topicTable.js";
import { parseJsonWith } from "../../shared/validation.js";
import { topicFamily } from "../health/topicFamily.js";
import type { InFlightCounter } from "../InFlightCounter.js";
import { topicMatches } from "./topicMatches.js";

export interface MqttBusOptions {
  url: string;
  clientId: string;
  username?: string;
  password?: string;
  logger: Logger;
  /** retained message published by the broker if this client drops without saying goodbye */
  will?: { topic: string; payload: string; retain: boolean };
  /** counts this client's messages (see InFlightCounter) */
  inFlight?: InFlightCounter;
  /** TLS to the broker (mqtts://, wss://): PEM contents; rejectUnauthorized false only for test brokers */
  tls?: { ca?: Buffer; cert?: Buffer; key?: Buffer; rejectUnauthorized: boolean };
  /** where dropped payloads are counted by topic family (`/api/health`); default this process's registry */
  rejectedInput?: RejectedInput;
}

type Handler = (topic: string, payload: Buffer) => void;

export interface PublishOptions {
  retain?: boolean;
  qos?: 0 | 1;
  /**
   * `JSON.stringify(payload)`, when the caller has it already (the cleaner compares each state's text with
   * the last one's before publishing it): sent as it is instead of serialising the payload a second time
   */
  json?: string;
  /**
   * A message worth sending only now (a command whose sender waits for its reply a few seconds): while the
   * link is down it is refused with an error instead of queued, so it cannot arrive minutes later, after
   * its sender gave up, and start the robot unasked. Also refused while mqtt.js, just reconnected, is still
   * sending again what it had not got acknowledged: it would hold the message back, unnumbered, where
   * `signal` cannot withdraw it.
   */
  live?: boolean;
  /**
   * Given up on: when it aborts before the broker has acknowledged the message, the message is withdrawn
   * from mqtt.js (`removeOutgoingMessage`) and the publish rejects. mqtt.js keeps a QoS 1 message until its
   * PUBACK and sends it again after a reconnect: a command the console stopped waiting for (and answered
   * 504) would otherwise reach the cleaner once the link was back, and start the robot unasked.
   */
  signal?: AbortSignal;
}

/** What `publish` throws for a `live` message while the link to the broker is down. */
export class BrokerUnreachableError extends Error {}

/** A handler and the topics it has had a message on (dispatch skips the retained copies of those). */
interface Subscriber {
  onMessage: Handler;
  heard: Set<string>;
}

/** Longest reason logged for a dropped payload. */
const MAX_LOGGED_ERROR = 500;

/** QoS 1 messages (commands, events, logs) kept for the broker while the link is down; later ones are dropped. */
export const OFFLINE_QUEUE_MAX = 1000;

/**
 * One component's MQTT connection, typed by the topic table (shared/topicTable.ts): a publish must fit its
 * topic's schema to compile, and a subscription validates what it receives against it: a payload that fails
 * is dropped with a warning and counted in `rejected`, never handed to the component (ARCHITECTURE §3).
 */
export class MqttBus {
  private client: MqttClient | null = null;
  private readonly handlers = new Map<string, Subscriber[]>();
  /** payloads dropped because they failed their schema, per topic filter */
  readonly rejected = new Map<string, number>();

  /** the retained "birth" message announce() set: sent again after every reconnect */
  private announcement: { topic: Topic<TopicName>; payload: () => TopicInput<TopicName> } | null = null;
  /** the latest payload published retained, per topic: published again after every reconnect */
  private readonly retainedSent = new Map<string, { payload: string | Buffer; qos: 0 | 1 }>();
  /** publishes handed to mqtt.js since the link went down (it sends them once it is back) */
  private queuedOffline = 0;
  /** publishes left out since the link went down (see publishRaw) */
  private droppedOffline = 0;
  /** publishes not yet acknowledged by the broker: `stop` waits for them while the link is up */
  private readonly unacked = new Set<Promise<unknown>>();
  /**
   * mqtt.js's "connect" came and no "close" since: it emits "connect" only once it has sent again what was
   * not acknowledged before the link dropped, while `client.connected` is true from the CONNACK on
   */
  private linkUp = false;

  constructor(private readonly opts: MqttBusOptions) {}

  async start(): Promise<void> {
    const { url, clientId, username, password, will, tls } = this.opts;
    const client = mqtt.connect(url, {
      clientId,
      username,
      password,
      ...(tls ? { ...tls } : {}),
      protocolVersion: 4, // aedes speaks MQTT 3.1.1
      reconnectPeriod: 1000,
      connectTimeout: 10_000,
      ...(will
        ? { will: { topic: will.topic, payload: Buffer.from(will.payload), retain: will.retain, qos: 1 } }
        : {}),
    });
    this.client = client;
    client.on("connect", () => (this.linkUp = true));
    client.on("close", () => (this.linkUp = false));
    client.on("message", (topic, payload, packet) => {
      if (this.opts.inFlight) this.opts.inFlight.received++;
      this.dispatch(topic, payload, packet.retain);
    });
    client.on("error", (err) => this.opts.logger.warn({ err: err.message }, "mqtt error"));
    // Re-subscribe after a broker restart; clean sessions forget subscriptions.
    client.on("connect", (ack) => {
      // Small messages must not wait for Nagle's algorithm (up to 40 ms with delayed ACKs on Linux).
      (client.stream as { setNoDelay?: (on: boolean) => void }).setNoDelay?.(true);
      if (!ack.sessionPresent && this.handlers.size > 0) {
        // new subscriptions: the retained messages the broker sends now are what every handler should have
        for (const list of this.handlers.values()) for (const s of list) s.heard.clear();
        void this.resubscribe();
      }
    });
    // After the subscriptions (same connection, so in order): while we were away the broker may have sent
    // our will, or lost its retained messages in a restart; say again that we are here.
    client.on("connect", () => {
      if (this.droppedOffline > 0)
        this.opts.logger.warn(
          { dropped: this.droppedOffline },
          "publishes left out while the broker was unreachable (retained ones are sent again now)",
        );
      this.queuedOffline = this.droppedOffline = 0;
      // on the first connect only what was published before it (and noted, not sent) is there
      this.republishRetained();
      if (this.announcement)
        this.send(this.announcement.topic, this.announcement.payload(), { retain: true });
    });
    await new Promise<void>((resolve, reject) => {
      const onError = (err: Error) => {
        client.removeListener("connect", onConnect);
        void client.endAsync(true);
        reject(new Error(`cannot connect to MQTT ${url} as ${clientId}: ${err.message}`));
      };
      const onConnect = () => {
        client.removeListener("error", onError);
        resolve();
      };
      client.once("connect", onConnect);
      client.once("error", onError);
    });
  }

  async stop(): Promise<void> {
    const client = this.client;
    this.client = null;
    this.handlers.clear();
    this.announcement = null;
    if (!client) return;
    // A graceful end waits for the acks of the QoS 1 messages in flight (the last state, the presence's
    // goodbye): with the broker gone it would wait for ever, reconnecting (a whole deployment stopped at
    // once hung so), and a later forced end is ignored. So: wait for them only while the link is up, then
    // end gracefully if it still is, else at once (the broker's will says the component went offline).
    await acksOrLinkDown(client, [...this.unacked]);
    await client.endAsync(!client.connected);
  }

  get connected(): boolean {
    return this.client?.connected ?? false;
  }

  /**
   * Publish a payload as JSON (QoS 1: commands and state must not be lost on a healthy link). The topic's
   * type (shared/topicTable.ts) decides what the payload may be: a wrong one does not compile.
   */
  async publish<K extends TopicName>(
    topic: Topic<K>,
    payload: TopicInput<K>,
    opts: PublishOptions = {},
  ): Promise<void> {
    await this.publishRaw(topic, opts.json ?? JSON.stringify(payload), opts);
  }

  /**
   * Publish bytes as they are, on any topic, unchecked: for the fuzz tests, which send garbage on purpose,
   * and the reconnect republish below. Components publish typed payloads with `publish`.
   */
  async publishRaw(
    topic: string,
    payload: string | Buffer,
    opts: Omit<PublishOptions, "json"> = {},
  ): Promise<void> {
    const client = this.requireClient();
    if (opts.live && !(client.connected && this.linkUp))
      throw new BrokerUnreachableError(`the MQTT broker is unreachable: nothing was sent on ${topic}`);
    if (opts.retain) this.retainedSent.set(topic, { payload, qos: opts.qos ?? 1 });
    if (!client.connected) {
      // mqtt.js keeps every publish made while the link is down, without limit, and sends the backlog once
      // it is back: an outage of an external broker grew every process (20,000 readings held 40 MB) and
      // ended in a burst of stale messages. A retained message's latest value goes out again on reconnect
      // (republishRetained) and a QoS 0 one is replaced by the next, so neither is queued; QoS 1 messages
      // (commands, events, logs) are, up to OFFLINE_QUEUE_MAX.
      if (opts.retain || opts.qos === 0 || this.queuedOffline >= OFFLINE_QUEUE_MAX) {
        this.droppedOffline++;
        return;
      }
      this.queuedOffline++;
    }
    if (this.opts.inFlight) this.opts.inFlight.published++;
    const options = { qos: opts.qos ?? 1, retain: opts.retain ?? false } as const;
    const sent = opts.signal
      ? publishWithdrawable(client, topic, payload, options, opts.signal)
      : client.publishAsync(topic, payload, options);
    this.unacked.add(sent);
    try {
      await sent;
    } finally {
      this.unacked.delete(sent);
    }
  }

  /**
   * A broker restarted without persistence (Mosquitto's default) has lost every retained message: the
   * robot's state, the settings, the scene. Each publisher says its own again once it is back; harmless
   * when the broker kept them (the same latest value).
   */
  private republishRetained(): void {
    for (const [topic, { payload, qos }] of this.retainedSent) {
      if (topic === this.announcement?.topic) continue; // announce() sends a fresh one
      this.publishRaw(topic, payload, { retain: true, qos }).catch((err: unknown) =>
        this.opts.logger.warn({ err: (err as Error).message, topic }, "republish failed"),
      );
    }
  }

  /**
   * Publish a retained "birth" message now and again after every reconnect (the counterpart of the will:
   * presence). `payload` is called each time, so it can carry the time.
   */
  async announce<K extends TopicName>(topic: Topic<K>, payload: () => TopicInput<K>): Promise<void> {
    this.announcement = { topic, payload };
    await this.publish(topic, payload(), { retain: true });
  }

  /** Fire-and-forget publish; a failure is logged, never thrown (for effects from timers and handlers). */
  send<K extends TopicName>(topic: Topic<K>, payload: TopicInput<K>, opts: PublishOptions = {}): void {
    this.publish(topic, payload, opts).catch((err: unknown) =>
      this.opts.logger.warn({ err: (err as Error).message, topic }, "publish failed"),
    );
  }

  /**
   * Subscribe to a topic (or a filter within one topic of the table, `topicFilter`): `onMessage` only ever
   * sees payloads that passed the topic's schema, typed by it.
   */
  async subscribe<K extends TopicName>(
    topic: Topic<K>,
    onMessage: (value: TopicPayload<K>, topic: string) => void,
  ): Promise<void> {
    const schema = topicSchemaOf(topic) as z.ZodType<TopicPayload<K>>;
    await this.listen(topic, schema, onMessage);
  }

  /**
   * Subscribe to any filter and receive any JSON, unchecked: for relays that pass messages on as they are
   * (the browser bridge, whose browsers validate) and tests that watch everything (`#`).
   */
  async subscribeUntyped(filter: string, onMessage: (value: unknown, topic: string) => void): Promise<void> {
    await this.listen(filter, z.unknown(), onMessage);
  }

  private async listen<T>(
    filter: string,
    schema: z.ZodType<T>,
    onMessage: (value: T, topic: string) => void,
  ): Promise<void> {
    const handler: Handler = (topic, payload) => {
      const parsed = parseJsonWith(schema, payload.toString("utf8"));
      if (!parsed.ok) {
        this.rejected.set(filter, (this.rejected.get(filter) ?? 0) + 1);
        (this.opts.rejectedInput ?? rejectedInput).countMqtt(topicFamily(filter));
        // Capped: the reason may quote the input (an unknown key), and a hostile payload must not bloat the log.
        const error = parsed.error.slice(0, MAX_LOGGED_ERROR);
        this.opts.logger.warn({ topic, error }, "dropped a payload that fails its schema");
        return;
      }
      try {
        onMessage(parsed.value, topic);
      } catch (err) {
        // One handler's bug must not take the connection (or the other handlers) down.
        this.opts.logger.error({ topic, err: (err as Error).stack }, "message handler failed");
      }
    };
    await this.subscribeRaw(filter, handler);
  }

  /**
   * Subscribe to payloads that are not ours to validate as JSON: another system's topics (Home Assistant's
   * `online` on its status topic, an empty retained message that deletes a config). The handler checks them.
   */
  async subscribeRaw(filter: string, onMessage: (topic: string, payload: Buffer) => void): Promise<void> {
    const list = this.handlers.get(filter);
    const subscriber = { onMessage, heard: new Set<string>() };
    if (list) list.push(subscriber);
    else this.handlers.set(filter, [subscriber]);
    // mqtt.js sends no SUBSCRIBE for a filter this client already has, and only a SUBSCRIBE makes the
    // broker send what is retained: a second handler on a filter would never hear a message retained before
    // it came (a console started after the cleaner listed no presence). So subscribe again; the handlers
    // that have those messages already skip the copies (dispatch).
    // (mqtt.js types the map as an index signature and `resubscribe` at once, which no literal satisfies)
    const again = { [filter]: { qos: 1 }, resubscribe: true } as unknown as ISubscriptionMap;
    await this.requireClient().subscribeAsync(list ? again : filter, { qos: 1 });
  }

  private async resubscribe(): Promise<void> {
    const client = this.client;
    if (!client) return;
    try {
      await client.subscribeAsync([...this.handlers.keys()], { qos: 1 });
    } catch (err) {
      this.opts.logger.warn({ err: (err as Error).message }, "resubscribe failed");
    }
  }

  /**
   * Hands a message to every handler whose filter matches. A retained copy (`retained`: the broker sends
   * those only for a new subscription, MQTT 3.1.1 §3.3.1.3) goes only to the handlers that have heard nothing
   * on its topic yet: the others have it, or something newer, from their own subscription.
   */
  private dispatch(topic: string, payload: Buffer, retained: boolean): void {
    for (const [filter, list] of this.handlers) {
      if (!topicMatches(filter, topic)) continue;
      for (const s of list) {
        if (retained && s.heard.has(topic)) continue;
        s.heard.add(topic);
        s.onMessage(topic, payload);
      }
    }
  }

  private requireClient(): MqttClient {
    if (!this.client) throw new Error(`MQTT client ${this.opts.clientId} is not started`);
    return this.client;
  }
}

/**
 * `client.publish`, withdrawn when `signal` aborts before the broker acknowledged it (see PublishOptions
 * `signal`). mqtt.js numbers a QoS 1 message and keeps it under that number as it takes it, at once unless it
 * is still sending its backlog after a reconnect (which `live` refuses); a message it held back unnumbered
 * cannot be withdrawn, and goes out.
 */
function publishWithdrawable(
  client: MqttClient,
  topic: string,
  payload: string | Buffer,
  options: { qos: 0 | 1; retain: boolean },
  signal: AbortSignal,
): Promise<void> {
  return new Promise((resolve, reject) => {
    if (signal.aborted) return reject(new Error(`given up before it was sent on ${topic}`));
    let held: number | null = null;
    const withdraw = () => {
      // its callback then fails ("Message removed"), which rejects this promise
      if (held !== null && client.outgoing[held]) client.removeOutgoingMessage(held);
    };
    const done = (err?: Error) => {
      signal.removeEventListener("abort", withdraw);
      if (err) reject(err);
      else resolve();
    };
    signal.addEventListener("abort", withdraw, { once: true });
    client.publish(topic, payload, options, done);
    const id = client.getLastMessageId();
    if (client.outgoing[id]?.cb === done) held = id;
  });
}

/** Resolves once every publish in `pending` is acknowledged (or failed), or `client`'s link is down. */
function acksOrLinkDown(client: MqttClient, pending: readonly Promise<unknown>[]): Promise<void> {
  if (!client.connected || pending.length === 0) return Promise.resolve();
  return new Promise((resolve) => {
    const done = () => {
      client.removeListener("close", done);
      resolve();
    };
    client.on("close", done);
    void Promise.allSettled(pending).then(done);
  });
}

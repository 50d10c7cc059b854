import mqtt, { type MqttClient } from "mqtt";
import type { z } from "zod";
import type { Logger } from "../../shared/logger.js";
import { parseJsonWith } from "../../shared/validation.js";
import type { Traffic } from "./Traffic.js";

export interface MqttBusOptions {
  url: string;
  clientId: string;
  username?: string;
  password?: string;
  logger: Logger;
  /** retained message published by the broker if this client drops without saying goodbye */
  will?: { topic: string; payload: string; retain: boolean };
  /** counts this client's messages (see Traffic) */
  traffic?: Traffic;
}

type Handler = (topic: string, payload: Buffer) => void;

/**
 * One component's MQTT connection. Every subscription names the zod schema of its payload: a payload that
 * fails it is dropped with a warning and counted in `rejected`, never handed to the component (ARCHITECTURE §3).
 */
export class MqttBus {
  private client: MqttClient | null = null;
  private readonly handlers = new Map<string, Handler[]>();
  /** payloads dropped because they failed their schema, per topic filter */
  readonly rejected = new Map<string, number>();

  constructor(private readonly opts: MqttBusOptions) {}

  async start(): Promise<void> {
    const { url, clientId, username, password, will } = this.opts;
    const client = mqtt.connect(url, {
      clientId,
      username,
      password,
      protocolVersion: 4, // aedes speaks MQTT 3.1.1
      reconnectPeriod: 1000,
      connectTimeout: 10_000,
      ...(will
        ? { will: { topic: will.topic, payload: Buffer.from(will.payload), retain: will.retain, qos: 1 } }
        : {}),
    });
    this.client = client;
    client.on("message", (topic, payload) => {
      if (this.opts.traffic) this.opts.traffic.received++;
      this.dispatch(topic, payload);
    });
    client.on("error", (err) => this.opts.logger.warn({ err: err.message }, "mqtt error"));
    // Re-subscribe after a broker restart; clean sessions forget subscriptions.
    client.on("connect", (ack) => {
      // Small messages must not wait for Nagle's algorithm (up to 40 ms with delayed ACKs on Linux).
      (client.stream as { setNoDelay?: (on: boolean) => void }).setNoDelay?.(true);
      if (!ack.sessionPresent && this.handlers.size > 0) void this.resubscribe();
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
    if (client) await client.endAsync();
  }

  get connected(): boolean {
    return this.client?.connected ?? false;
  }

  /** Publish a typed payload as JSON (QoS 1: commands and state must not be lost on a healthy link). */
  async publish(
    topic: string,
    payload: unknown,
    opts: { retain?: boolean; qos?: 0 | 1 } = {},
  ): Promise<void> {
    const client = this.requireClient();
    if (this.opts.traffic) this.opts.traffic.published++;
    await client.publishAsync(topic, JSON.stringify(payload), {
      qos: opts.qos ?? 1,
      retain: opts.retain ?? false,
    });
  }

  /** Fire-and-forget publish; a failure is logged, never thrown (for effects from timers and handlers). */
  send(topic: string, payload: unknown, opts: { retain?: boolean; qos?: 0 | 1 } = {}): void {
    this.publish(topic, payload, opts).catch((err: unknown) =>
      this.opts.logger.warn({ err: (err as Error).message, topic }, "publish failed"),
    );
  }

  /** Subscribe with validation; `onMessage` only ever sees payloads that passed `schema`. */
  async subscribe<T>(
    filter: string,
    schema: z.ZodType<T>,
    onMessage: (value: T, topic: string) => void,
  ): Promise<void> {
    const handler: Handler = (topic, payload) => {
      const parsed = parseJsonWith(schema, payload.toString("utf8"));
      if (!parsed.ok) {
        this.rejected.set(filter, (this.rejected.get(filter) ?? 0) + 1);
        this.opts.logger.warn({ topic, error: parsed.error }, "dropped a payload that fails its schema");
        return;
      }
      try {
        onMessage(parsed.value, topic);
      } catch (err) {
        // One handler's bug must not take the connection (or the other handlers) down.
        this.opts.logger.error({ topic, err: (err as Error).stack }, "message handler failed");
      }
    };
    const list = this.handlers.get(filter) ?? [];
    list.push(handler);
    this.handlers.set(filter, list);
    await this.requireClient().subscribeAsync(filter, { qos: 1 });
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

  private dispatch(topic: string, payload: Buffer): void {
    for (const [filter, list] of this.handlers) {
      if (!topicMatches(filter, topic)) continue;
      for (const h of list) h(topic, payload);
    }
  }

  private requireClient(): MqttClient {
    if (!this.client) throw new Error(`MQTT client ${this.opts.clientId} is not started`);
    return this.client;
  }
}

/** MQTT 3.1.1 §4.7: `+` matches one level, `#` the rest. */
export function topicMatches(filter: string, topic: string): boolean {
  const f = filter.split("/");
  const t = topic.split("/");
  for (let i = 0; i < f.length; i++) {
    const part = f[i];
    if (part === "#") return true;
    if (i >= t.length) return false;
    if (part !== "+" && part !== t[i]) return false;
  }
  return f.length === t.length;
}

import type { z } from "zod";
import { topicMatches } from "../../../../server/mqtt/MqttBus.js";
import { parseWith } from "../../../../shared/validation.js";

export interface Sent {
  topic: string;
  payload: unknown;
  retain: boolean;
}

/**
 * The two MqttBus methods devices use, in memory: what a component sends is recorded, `deliver` hands it a
 * message through the schema it subscribed with (a payload failing it is dropped, as MqttBus does).
 */
export class FakeBus {
  readonly sent: Sent[] = [];
  private readonly subs: Array<{ filter: string; handle: (payload: unknown, topic: string) => void }> = [];

  subscribe<T>(
    filter: string,
    schema: z.ZodType<T>,
    onMessage: (value: T, topic: string) => void,
  ): Promise<void> {
    this.subs.push({
      filter,
      handle: (payload, topic) => {
        const parsed = parseWith(schema, payload);
        if (parsed.ok) onMessage(parsed.value, topic);
      },
    });
    return Promise.resolve();
  }

  send(topic: string, payload: unknown, opts: { retain?: boolean } = {}): void {
    this.sent.push({
      topic,
      payload: JSON.parse(JSON.stringify(payload)) as unknown,
      retain: opts.retain ?? false,
    });
  }

  deliver(topic: string, payload: unknown): void {
    for (const s of this.subs) if (topicMatches(s.filter, topic)) s.handle(payload, topic);
  }

  on(topic: string): unknown[] {
    return this.sent.filter((s) => s.topic === topic).map((s) => s.payload);
  }

  last(topic: string): unknown {
    return this.on(topic).at(-1);
  }
}

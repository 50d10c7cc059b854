import { topicMatches } from "../../../../server/mqtt/topicMatches.js";
import {
  topicSchemaOf,
  type Topic,
  type TopicInput,
  type TopicName,
  type TopicPayload,
} from "../../../../shared/topicTable.js";
import { parseWith } from "../../../../shared/validation.js";

export interface Sent {
  topic: string;
  payload: unknown;
  retain: boolean;
}

/**
 * The two MqttBus methods components use, in memory and typed alike: what a component sends is recorded,
 * `deliver` plays the broker and hands it any message through its topic's schema (a payload failing it is
 * dropped, as MqttBus does).
 */
export class FakeBus {
  readonly sent: Sent[] = [];
  private readonly subs: Array<{ filter: string; handle: (payload: unknown, topic: string) => void }> = [];

  subscribe<K extends TopicName>(
    filter: Topic<K>,
    onMessage: (value: TopicPayload<K>, topic: string) => void,
  ): Promise<void> {
    const schema = topicSchemaOf(filter);
    this.subs.push({
      filter,
      handle: (payload, topic) => {
        const parsed = parseWith(schema, payload) as { ok: true; value: TopicPayload<K> } | { ok: false };
        if (parsed.ok) onMessage(parsed.value, topic);
      },
    });
    return Promise.resolve();
  }

  send<K extends TopicName>(topic: Topic<K>, payload: TopicInput<K>, opts: { retain?: boolean } = {}): void {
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

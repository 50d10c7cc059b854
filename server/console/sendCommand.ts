import { randomUUID } from "node:crypto";
import type { Clock } from "../../shared/clock.js";
import type { CmdReply } from "../../shared/messages.js";
import type { Topic, TopicInput } from "../../shared/topicTable.js";
import type { MqttBus } from "../mqtt/MqttBus.js";
import type { RobotDirectory } from "./RobotDirectory.js";

export interface SendCommandDeps {
  bus: Pick<MqttBus, "publish">;
  directory: Pick<RobotDirectory, "awaitReply">;
  /** the console's time for people: the command's stamp and the wait for its answer */
  wallClock: Clock;
}

/**
 * Send a command to a robot's cleaner (START, STOP on `cmd`; a carry-back or room switch on `roomCmd`) and
 * wait for its answer, at most `timeoutMs`; null when none came (the caller says so: 504). Throws
 * BrokerUnreachableError at once while the broker is unreachable: nothing was sent. A command must never take
 * effect after its sender was told it got no answer, so it is stamped (`ts`: a cleaner that gets it late
 * refuses it, shared/staleCommand.ts) and, once the wait is over, withdrawn from the console's MQTT client,
 * which would otherwise send it again after a reconnect.
 */
export async function sendCommand<K extends "cmd" | "roomCmd">(
  deps: SendCommandDeps,
  topic: Topic<K>,
  command: Unstamped<TopicInput<K>>,
  timeoutMs: number,
): Promise<CmdReply | null> {
  const id = randomUUID();
  const message = { ...command, id, ts: Math.round(deps.wallClock.now()) } as TopicInput<K>;
  const reply = deps.directory.awaitReply(id, timeoutMs);
  const done = new AbortController();
  const sent = deps.bus.publish(topic, message, { live: true, signal: done.signal });
  // once the answer is in (or the wait is over), how the publish ends is no news: withdrawn, at the latest
  sent.catch(() => undefined);
  try {
    // rejects at once when the broker is unreachable; else the broker's PUBACK, or the answer, comes first
    await Promise.race([sent, reply]);
    return await reply;
  } finally {
    // answered or not, it must not go out again: acknowledged, this does nothing
    done.abort();
  }
}

/** A command as its sender words it: `sendCommand` gives it its id and its stamp (of each kind of a union). */
type Unstamped<T> = T extends unknown ? Omit<T, "id" | "ts"> : never;

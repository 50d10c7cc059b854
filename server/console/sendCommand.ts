import { randomUUID } from "node:crypto";
import type { Clock } from "../../shared/clock.js";
import type { Cmd, CmdReply } from "../../shared/messages.js";
import { topics } from "../../shared/topics.js";
import type { MqttBus } from "../mqtt/MqttBus.js";
import type { RobotDirectory } from "./RobotDirectory.js";

export interface SendCommandDeps {
  bus: Pick<MqttBus, "publish">;
  directory: Pick<RobotDirectory, "awaitReply">;
  /** the console's time for people: the command's stamp and the wait for its answer */
  wallClock: Clock;
}

/**
 * Send a START or STOP to a robot's cleaner and wait for its answer, at most `timeoutMs`; null when none
 * came (the caller says so: 504). Throws BrokerUnreachableError at once while the broker is unreachable:
 * nothing was sent. A command must never take effect after its sender was told it got no answer, so it is
 * stamped (`ts`: a cleaner that gets it late refuses it, shared/staleCommand.ts) and, once the wait is
 * over, withdrawn from the console's MQTT client, which would otherwise send it again after a reconnect.
 */
export async function sendCommand(
  deps: SendCommandDeps,
  robot: string,
  cmd: Cmd["cmd"],
  user: string,
  timeoutMs: number,
): Promise<CmdReply | null> {
  const message: Cmd = { cmd, id: randomUUID(), user, ts: Math.round(deps.wallClock.now()) };
  const reply = deps.directory.awaitReply(message.id, timeoutMs);
  const done = new AbortController();
  const sent = deps.bus.publish(topics.cmd(robot), message, { live: true, signal: done.signal });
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

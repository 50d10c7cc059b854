import type { StopReason } from "../../../shared/messages.js";
import type { Effect } from "./Effect.js";
import type { Session, Transition } from "./Session.js";

/**
 * End a run before its time: halt the robot, blinker off, and say why. The map is not saved (R-Map: only a
 * complete run is). `after` are effects to run once the robot is halted (the reply to a STOP).
 */
export function stopRun(
  session: Session,
  reason: StopReason,
  message: string,
  now: number,
  after: Effect[] = [],
): Transition {
  const seq = session.nextSeq;
  return {
    session: {
      ...session,
      phase: "stopped",
      reason,
      message,
      endedAt: now,
      plan: [],
      inFlight: null,
      backing: null,
      waitUntil: null,
      arrivedAt: null,
      nextSeq: seq + 1,
      moves: session.moves + 1,
    },
    effects: [
      { type: "move", move: { move: "h", ms: 0, seq } },
      { type: "blinker", payload: "off" },
      { type: "log", level: "warn", message: `cleaning stopped: ${message}`, data: { reason } },
      ...after,
    ],
  };
}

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
  const { inFlight, backing, partway } = session;
  // where the robot stood when the move the halt cuts short began: part-way into the tile ahead, or
  // backing up (a backward backing starts that far into the tile ahead, a forward one that far behind)
  const fromMs = backing ? (backing.move === "s" ? backing.remainingMs : -backing.remainingMs) : partway;
  return {
    session: {
      ...session,
      phase: "stopped",
      reason,
      message,
      endedAt: now,
      plan: [],
      inFlight: null,
      halted: inFlight ? { move: inFlight, fromMs } : null,
      backing: null,
      partway: 0,
      waitUntil: null,
      arrivedAt: null,
      nextSeq: seq + 1,
      // the halt is no move (a move is a translation or a turn: the lower bound's count, the bench's and a
      // recording's figures), so a stopped run's history row and its replay show the same moves
    },
    effects: [
      { type: "move", move: { move: "h", ms: 0, seq } },
      { type: "blinker", payload: "off" },
      { type: "log", level: "warn", message: `cleaning stopped: ${message}`, data: { reason } },
      ...after,
    ],
  };
}

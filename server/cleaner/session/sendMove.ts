import type { MoveKind } from "../../../shared/messages.js";
import type { Session, Transition } from "./Session.js";

/** Send one move to the robot: it is the one in flight until its moveDone or collision. */
export function sendMove(session: Session, move: MoveKind, ms: number, now: number): Transition {
  const seq = session.nextSeq;
  const duration = Math.round(ms);
  return {
    session: {
      ...session,
      inFlight: { seq, move, ms: duration, sentAt: now },
      nextSeq: seq + 1,
      moves: session.moves + 1,
    },
    effects: [{ type: "move", move: { move, ms: duration, seq } }],
  };
}

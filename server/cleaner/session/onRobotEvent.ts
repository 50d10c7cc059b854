import type { RobotEvent } from "../../../shared/messages.js";
import { FACING_DELTA, turnLeft, turnRight } from "../../../shared/tiles.js";
import { driveOn } from "./driveOn.js";
import { blockedBacking, bumped } from "./onCollision.js";
import { isRunning, type InFlight, type Session, type Transition } from "./Session.js";
import { settleHalted } from "./settleHalted.js";
import { stopRun } from "./stopRun.js";

function unchanged(session: Session): Transition {
  return { session, effects: [] };
}

/** The move finished: dead reckoning, clean the tile entered, plan on. */
function moveDone(session: Session, done: InFlight, now: number): Transition {
  const { pose } = session;
  const idle = { ...session, inFlight: null };
  // moving back onto the tile is over (each try asks for all that is left): the robot is on its tile again
  if (session.backing !== null) return driveOn({ ...idle, backing: null, partway: 0 }, now);
  switch (done.move) {
    case "w":
    case "s": {
      const sign = done.move === "w" ? 1 : -1;
      const { dc, dr } = FACING_DELTA[pose.facing];
      const next = { ...pose, col: pose.col + sign * dc, row: pose.row + sign * dr };
      // a suspect entered (a move resumed once what stopped it had gone) is floor: t, p, then 1
      const map = session.map.recheck(next).visit(next);
      return driveOn({ ...idle, pose: next, partway: 0, map }, now);
    }
    case "a":
      return driveOn({ ...idle, pose: { ...pose, facing: turnLeft(pose.facing) } }, now);
    case "d":
      return driveOn({ ...idle, pose: { ...pose, facing: turnRight(pose.facing) } }, now);
    case "h":
      return driveOn(idle, now);
  }
}

/**
 * moveDone, collision and connection events from the robot adapter. An event about any move but the one
 * in flight (a late answer, another run's move, a collision naming no move) changes nothing.
 */
export function onRobotEvent(session: Session, event: RobotEvent, now: number): Transition {
  if (event.type === "connection") {
    const next = { ...session, robotConnected: event.connected };
    return !event.connected && isRunning(session)
      ? stopRun(next, "robot-lost", "the robot disconnected", now)
      : unchanged(next);
  }
  if (session.halted && event.seq === session.halted.move.seq) return settleHalted(session, event, now);
  const move = session.inFlight;
  if (!move || event.seq !== move.seq) return unchanged(session);
  if (event.type === "moveDone") return moveDone(session, move, now);
  if (session.backing !== null) return blockedBacking(session, event, move, now);
  if (move.move === "w" || move.move === "s") return bumped(session, event, move, now);
  // turns happen in place and are never interrupted (2018: rotations cannot be stopped): wait for moveDone.
  // Nothing fixed can touch a robot turning in place: the object moves.
  const learnt = session.strategy.rechecks.sawMove(session.map, session.memory.ledger, event.object);
  return {
    session: { ...session, map: learnt.map, memory: { ...session.memory, ledger: learnt.ledger } },
    effects: [
      { type: "log", level: "warn", message: `${event.object} touched the robot while it was turning` },
    ],
  };
}

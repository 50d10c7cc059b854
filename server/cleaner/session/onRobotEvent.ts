import type { RobotEvent } from "../../../shared/messages.js";
import { FACING_DELTA, turnLeft, turnRight } from "../../../shared/tiles.js";
import { driveOn } from "./driveOn.js";
import type { Effect } from "./Effect.js";
import { sendMove } from "./sendMove.js";
import { isRunning, type InFlight, type Session, type Transition } from "./Session.js";
import { stopRun } from "./stopRun.js";

/**
 * Collisions while backing up before the robot counts as lost. Whatever blocks the way back came after the
 * robot (the robot had just been there): something moving, so the tries wait longer each time for it to
 * pass, BACKING_RETRY_MS × 2^(n-1) after the n-th, at most BACKING_RETRY_MAX_MS (about a minute in all).
 */
export const MAX_BACKING_TRIES = 16;
const BACKING_RETRY_MS = 250;
const BACKING_RETRY_MAX_MS = 4000;

type Collision = Extract<RobotEvent, { type: "collision" }>;

function unchanged(session: Session): Transition {
  return { session, effects: [] };
}

/** The move finished: dead reckoning, clean the tile entered, plan on. */
function moveDone(session: Session, done: InFlight, now: number): Transition {
  const { pose } = session;
  const idle = { ...session, inFlight: null };
  switch (done.move) {
    case "w": {
      const { dc, dr } = FACING_DELTA[pose.facing];
      const next = { ...pose, col: pose.col + dc, row: pose.row + dr };
      return driveOn({ ...idle, pose: next, map: session.map.visit(next) }, now);
    }
    case "a":
      return driveOn({ ...idle, pose: { ...pose, facing: turnLeft(pose.facing) } }, now);
    case "d":
      return driveOn({ ...idle, pose: { ...pose, facing: turnRight(pose.facing) } }, now);
    case "s":
    case "h":
      // the backing is over (each try asks for all that is left): the robot is back on its tile
      return driveOn({ ...idle, backing: null }, now);
  }
}

/** The forward move hit something: mark the tile ahead, back up as far as it went, plan again. */
function bumped(session: Session, hit: Collision, move: InFlight, now: number): Transition {
  const { pose } = session;
  const { dc, dr } = FACING_DELTA[pose.facing];
  const ahead = { col: pose.col + dc, row: pose.row + dr };
  let { map, memory } = session;
  let log: Effect;
  if (map.contains(ahead)) {
    const marked = session.strategy.rechecks.bump(map, memory.ledger, ahead, now, {
      object: hit.object,
      elapsedMs: hit.elapsedMs ?? null,
      facing: pose.facing,
    });
    map = marked.map;
    memory = { ...memory, ledger: marked.ledger };
    const data = { object: hit.object, col: ahead.col, row: ahead.row, tile: map.get(ahead) };
    log = {
      type: "log",
      level: "info",
      message: `bumped into ${hit.object} at (${ahead.col},${ahead.row})`,
      data,
    };
  } else {
    // the room's edge: nothing outside the map to mark (a correct map never plans a move there)
    const message = `bumped into ${hit.object} at the edge of the room, beyond (${pose.col},${pose.row})`;
    log = { type: "log", level: "warn", message, data: { object: hit.object } };
  }
  const elapsed = hit.elapsedMs ?? Math.min(move.ms, Math.max(0, now - move.sentAt));
  const backMs = Math.round(elapsed);
  const next: Session = { ...session, map, memory, bumps: session.bumps + 1, inFlight: null };
  const after =
    backMs > 0
      ? sendMove({ ...next, backing: { remainingMs: backMs, failures: 0, retryAt: null } }, "s", backMs, now)
      : driveOn(next, now);
  return { session: after.session, effects: [log, ...after.effects] };
}

/** Something is behind the robot while it backs up: retry the rest a little later, a few times. */
function blockedBacking(session: Session, hit: Collision, move: InFlight, now: number): Transition {
  const backing = session.backing ?? { remainingMs: move.ms, failures: 0, retryAt: null };
  const elapsed = hit.elapsedMs ?? Math.max(0, now - move.sentAt);
  const remainingMs = Math.max(0, Math.round(backing.remainingMs - elapsed));
  const failures = backing.failures + 1;
  if (failures >= MAX_BACKING_TRIES)
    return stopRun(
      session,
      "robot-lost",
      `the robot cannot back away: ${hit.object} blocked it ${failures} times`,
      now,
    );
  // it came from where the robot had just been: it moves
  const learnt = session.strategy.rechecks.sawMove(session.map, session.memory.ledger, hit.object);
  const idle: Session = {
    ...session,
    map: learnt.map,
    memory: { ...session.memory, ledger: learnt.ledger },
    inFlight: null,
  };
  if (remainingMs === 0) return driveOn({ ...idle, backing: null }, now);
  const log: Effect = { type: "log", level: "warn", message: `bumped into ${hit.object} while backing up` };
  const retryAt = now + Math.min(BACKING_RETRY_MAX_MS, BACKING_RETRY_MS * 2 ** (failures - 1));
  return { session: { ...idle, backing: { remainingMs, failures, retryAt } }, effects: [log] };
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
  const move = session.inFlight;
  if (!move || event.seq !== move.seq) return unchanged(session);
  if (event.type === "moveDone") return moveDone(session, move, now);
  if (move.move === "w") return bumped(session, event, move, now);
  if (move.move === "s") return blockedBacking(session, event, move, now);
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

import type { RobotEvent } from "../../../shared/messages.js";
import { FACING_DELTA, reverse } from "../../../shared/tiles.js";
import { driveOn } from "./driveOn.js";
import type { Effect } from "./Effect.js";
import { sendMove } from "./sendMove.js";
import type { InFlight, Session, Transition } from "./Session.js";
import { stopRun } from "./stopRun.js";

/**
 * Collisions while moving back onto the robot's tile before the robot counts as lost. Whatever blocks the
 * way back came after the robot (the robot had just been there): something moving, so the tries wait longer
 * each time for it to pass, BACKING_RETRY_MS × 2^(n-1) after the n-th, at most BACKING_RETRY_MAX_MS (about a
 * minute in all).
 */
export const MAX_BACKING_TRIES = 16;
const BACKING_RETRY_MS = 250;
const BACKING_RETRY_MAX_MS = 4000;

export type Collision = Extract<RobotEvent, { type: "collision" }>;

/**
 * A translation hit something: mark the tile it was entering (ahead going forward, behind going backward)
 * and plan again, after moving back onto the robot's tile as far as it went when the strategy realigns at
 * once (always after going backward, or off the room's edge), else from where it stands (Session.partway).
 */
export function bumped(session: Session, hit: Collision, move: InFlight, now: number): Transition {
  const { pose, partway } = session;
  const forward = move.move === "w";
  const heading = forward ? pose.facing : reverse(pose.facing);
  const { dc, dr } = FACING_DELTA[heading];
  const cell = { col: pose.col + dc, row: pose.row + dr };
  // how far from its tile's border the robot stopped: this move's time, plus what it stood into it before
  // (a backward move from part-way ahead first went that far back onto its own tile)
  const elapsed = hit.elapsedMs ?? Math.min(move.ms, Math.max(0, now - move.sentAt));
  const into = forward ? partway + Math.round(elapsed) : Math.round(elapsed) - partway;
  // hit from behind while still part-way ahead: it stands there still (nothing fixed is on its own tile)
  const ahead = into < 0 ? -into : 0;
  const depth = Math.max(0, into);
  let { map, memory } = session;
  let log: Effect;
  if (map.contains(cell)) {
    const marked = session.strategy.rechecks.bump(map, memory.ledger, cell, now, {
      object: hit.object,
      elapsedMs: (hit.elapsedMs === undefined && partway === 0) || ahead > 0 ? null : depth,
      facing: heading,
    });
    map = marked.map;
    memory = { ...memory, ledger: marked.ledger };
    const data = { object: hit.object, col: cell.col, row: cell.row, tile: map.get(cell) };
    log = {
      type: "log",
      level: "info",
      message: `bumped into ${hit.object} at (${cell.col},${cell.row})`,
      data,
    };
  } else {
    // the room's edge: nothing outside the map to mark (a correct map never plans a move there)
    const message = `bumped into ${hit.object} at the edge of the room, beyond (${pose.col},${pose.row})`;
    log = { type: "log", level: "warn", message, data: { object: hit.object } };
  }
  const next: Session = { ...session, map, memory, bumps: session.bumps + 1, inFlight: null, partway: 0 };
  // the strategy's realign rule: after every bump (2018, seed.ts), or only off the tile and only before a
  // move that is not the same move resumed (driveOn)
  const back = forward ? "s" : "w";
  const backNow = session.strategy.realign === "always" || (depth > 0 && (!forward || !map.contains(cell)));
  const backing = { move: back, remainingMs: depth, failures: 0, retryAt: null } as const;
  const after = backNow
    ? sendMove({ ...next, backing }, back, depth, now)
    : driveOn({ ...next, partway: forward ? depth : ahead }, now);
  return { session: after.session, effects: [log, ...after.effects] };
}

/** Something is in the way while the robot moves back onto its tile: retry the rest later, a few times. */
export function blockedBacking(session: Session, hit: Collision, move: InFlight, now: number): Transition {
  const backing = session.backing ?? { move: "s", remainingMs: move.ms, failures: 0, retryAt: null };
  const elapsed = hit.elapsedMs ?? Math.max(0, now - move.sentAt);
  const remainingMs = Math.max(0, Math.round(backing.remainingMs - elapsed));
  const failures = backing.failures + 1;
  if (failures >= MAX_BACKING_TRIES)
    return stopRun(
      session,
      "robot-lost",
      `the robot cannot move back onto its tile: ${hit.object} blocked it ${failures} times`,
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
  const how = backing.move === "s" ? "backing up" : "moving back onto its tile";
  const log: Effect = { type: "log", level: "warn", message: `bumped into ${hit.object} while ${how}` };
  const retryAt = now + Math.min(BACKING_RETRY_MAX_MS, BACKING_RETRY_MS * 2 ** (failures - 1));
  return { session: { ...idle, backing: { ...backing, remainingMs, failures, retryAt } }, effects: [log] };
}

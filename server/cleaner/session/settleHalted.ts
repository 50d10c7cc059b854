import type { RobotEvent } from "../../../shared/messages.js";
import { FACING_DELTA, turnLeft, turnRight, type Pose } from "../../../shared/tiles.js";
import type { Session, Transition } from "./Session.js";

/** Within this share of a tile's time from a tile's centre, the robot counts as on it. */
const SNAP = 1 / 20;

/**
 * The move a stop cut short has ended (its moveDone, or a collision): where did it leave the robot? A halt
 * stops a forward or backward move part-way between two tiles, and a turn on the nearer right angle
 * (sim/RobotKinematics). Dead reckoning follows, so the next run starts from where the robot really is:
 * part-way into a tile, it resumes the move or backs up before anything else (driveOn). How far it went is
 * the answer's elapsedMs, or, from a robot that does not say (a physical one), the time since the move was
 * sent.
 */
export function settleHalted(
  session: Session,
  event: Exclude<RobotEvent, { type: "connection" }>,
  now: number,
): Transition {
  if (!session.halted) return { session, effects: [] };
  const { move, fromMs } = session.halted;
  const settled: Session = { ...session, halted: null };
  const ran = Math.min(move.ms, event.elapsedMs ?? Math.max(0, now - move.sentAt));
  const { pose } = session;
  switch (move.move) {
    case "a":
    case "d": {
      if (ran * 2 < move.ms) return { session: settled, effects: [] };
      const facing = move.move === "a" ? turnLeft(pose.facing) : turnRight(pose.facing);
      return { session: { ...settled, pose: { ...pose, facing } }, effects: [] };
    }
    case "w":
    case "s":
      return alongTheLane(settled, fromMs + (move.move === "w" ? ran : -ran));
    case "h":
      return { session: settled, effects: [] };
  }
}

/** The robot stands `offsetMs` of a forward move ahead of its pose (< 0: behind): whole tiles move the pose. */
function alongTheLane(session: Session, offsetMs: number): Transition {
  const { tileMs } = session.settings;
  const { dc, dr } = FACING_DELTA[session.pose.facing];
  let pose: Pose = session.pose;
  let offset = offsetMs;
  while (offset >= tileMs * (1 - SNAP)) {
    pose = { ...pose, col: pose.col + dc, row: pose.row + dr };
    offset -= tileMs;
  }
  while (offset < -tileMs * SNAP) {
    pose = { ...pose, col: pose.col - dc, row: pose.row - dr };
    offset += tileMs;
  }
  if (!session.map.contains(pose))
    return {
      session,
      effects: [{ type: "log", level: "warn", message: "the halted robot's position is unclear" }],
    };
  const partway = offset > tileMs * SNAP ? Math.round(offset) : 0;
  return { session: { ...session, pose, partway }, effects: [] };
}

import type { Cmd } from "../../../shared/messages.js";
import { ObstacleLedger } from "../planner/ObstacleLedger.js";
import { TileMap } from "../planner/TileMap.js";
import { driveOn } from "./driveOn.js";
import type { Effect } from "./Effect.js";
import type { Session, Transition } from "./Session.js";
import { startRefusal } from "./startRefusal.js";

/** The saved map when it fits the room (R-Map), else the empty map and a warning. */
export function initialMap(
  session: Session,
  savedMap: string[] | null,
): { map: TileMap; log: Effect | null } {
  const { room, settings } = session;
  const empty = TileMap.empty(room.cols, room.rows);
  if (!settings.useMap || savedMap === null) return { map: empty, log: null };
  const ignored = (why: string): { map: TileMap; log: Effect } => ({
    map: empty,
    log: { type: "log", level: "warn", message: `the saved map is not used: ${why}` },
  });
  let saved: TileMap;
  try {
    saved = TileMap.fromSaved(savedMap);
  } catch (err) {
    return ignored((err as Error).message);
  }
  if (saved.cols !== room.cols || saved.rows !== room.rows)
    return ignored(`it is ${saved.cols}×${saved.rows}, the room is ${room.cols}×${room.rows}`);
  const message = `using the saved map: ${saved.count("x")} known obstacle tiles`;
  return { map: saved, log: { type: "log", level: "info", message } };
}

/**
 * Where the run begins. sonar1 has just seen the robot (START was accepted): when it reads what it reads with
 * the robot on the room's start pose, the robot is there, so the run begins from that pose whatever the last
 * run believed (a carry-back, a 2018 client that drove it, a part-way move: all forgotten; only the facing
 * is kept when the belief is on that tile already, since sonar1 cannot see it). Elsewhere in the
 * beam (a START_DISTANCE longer than the start's own reading) only dead reckoning knows, so it is kept.
 */
function startPose(session: Session): Pick<Session, "pose" | "partway" | "halted"> {
  const { room, readings, pose, partway, halted } = session;
  const seen = readings.sonar1?.value ?? null;
  const expected = room.startReading;
  const atStart =
    expected === undefined || (expected !== null && seen !== null && Math.abs(seen - expected) < 0.5);
  if (!atStart) return { pose, partway, halted };
  // sonar1 measures a distance, not a heading: a robot that dead reckoning already has on the start tile
  // (a run that stopped there, then turned) keeps the facing it believes; one believed elsewhere (carried
  // or driven back by someone else) is taken to stand as the room starts it
  const onStartTile = pose.col === room.robot.col && pose.row === room.robot.row;
  const facing = onStartTile ? pose.facing : room.robot.facing;
  return { pose: { ...room.robot, facing }, partway: 0, halted: null };
}

/**
 * START (R-Start, R-TempOk, R-TimeOk). Refused: reply ok:false with every reason, only `refusal` changes.
 * Accepted: a new run from the room's start pose (or, away from it, the pose dead reckoning believes:
 * `startPose`), the blinker on (R-BlinkHue) and the first move.
 */
export function startRun(session: Session, cmd: Cmd, savedMap: string[] | null, now: number): Transition {
  const reasons = startRefusal(session, now);
  if (reasons.length > 0) {
    // The last run's phase, reason and message stay: a refusal is shown beside them, not over them.
    const refusal = reasons.join("; ");
    return {
      session: { ...session, refusal: { reasons, at: now } },
      effects: [
        { type: "reply", reply: { id: cmd.id, ok: false, reason: refusal } },
        { type: "log", level: "info", message: `START from ${cmd.user} refused: ${refusal}` },
      ],
    };
  }
  const { map, log } = initialMap(session, savedMap);
  const from = startPose(session);
  const run: Session = {
    ...session,
    ...from,
    phase: "cleaning",
    reason: null,
    message: null,
    refusal: null,
    map: map.visit(from.pose),
    memory: { ledger: ObstacleLedger.empty(map.size, map.cols), gaveUp: false },
    plan: [],
    inFlight: null,
    backing: null,
    waitUntil: null,
    arrivedAt: null,
    moves: 0,
    bumps: 0,
    user: cmd.user,
    startedAt: now,
    endedAt: null,
  };
  const effects: Effect[] = [
    { type: "reply", reply: { id: cmd.id, ok: true } },
    { type: "blinker", payload: "on" },
    {
      type: "log",
      level: "info",
      message: `cleaning started by ${cmd.user} (${session.strategy.name} strategy)`,
    },
  ];
  if (log) effects.push(log);
  const first = driveOn(run, now);
  return { session: first.session, effects: [...effects, ...first.effects] };
}

import type { Cmd } from "../../../shared/messages.js";
import { ObstacleLedger } from "../planner/ObstacleLedger.js";
import { TileMap } from "../planner/TileMap.js";
import { driveOn } from "./driveOn.js";
import type { Effect } from "./Effect.js";
import type { Session, Transition } from "./Session.js";
import { startRefusal } from "./startRefusal.js";

/** The saved map when it fits the room (R-Map), else the empty map and a warning. */
function initialMap(session: Session, savedMap: string[] | null): { map: TileMap; log: Effect | null } {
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
 * START (R-Start, R-TempOk, R-TimeOk). Refused: reply ok:false with the reason, only `message` changes.
 * Accepted: a new run from the robot's current pose (the room's initial pose on the first run), the
 * blinker on (R-BlinkHue) and the first move.
 */
export function startRun(session: Session, cmd: Cmd, savedMap: string[] | null, now: number): Transition {
  const refusal = startRefusal(session, now);
  if (refusal !== null)
    return {
      session: { ...session, message: refusal },
      effects: [
        { type: "reply", reply: { id: cmd.id, ok: false, reason: refusal } },
        { type: "log", level: "info", message: `START from ${cmd.user} refused: ${refusal}` },
      ],
    };
  const { map, log } = initialMap(session, savedMap);
  const run: Session = {
    ...session,
    phase: "cleaning",
    reason: null,
    message: null,
    map: map.visit(session.pose),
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

import type { RoomInfo } from "../../../shared/scene.js";
import { ObstacleLedger } from "../planner/ObstacleLedger.js";
import type { Effect } from "./Effect.js";
import { isRunning, type Session, type Transition } from "./Session.js";
import { initialMap } from "./startRun.js";

/**
 * The simulated room put the robot on the start pose of `room`: a carry-back (the same room) or a switch
 * to another room. The cleaner knows where the robot is again: idle on the start pose, nothing part-way, no
 * plan, and the room's saved map (or an empty one) as what it knows, so the map is shown before START. The
 * last run is over and recorded (the console's history); the readings stay, the sonars report anew. The
 * shell asks the sim only while no run is going on; if one started meanwhile, nothing changes.
 */
export function carriedBack(
  session: Session,
  room: RoomInfo,
  user: string,
  savedMap: string[] | null,
): Transition {
  if (isRunning(session))
    return {
      session,
      effects: [{ type: "log", level: "warn", message: "the robot was carried back during a run: ignored" }],
    };
  const switched = room.name !== session.room.name;
  const { map, log } = initialMap({ ...session, room }, savedMap);
  const next: Session = {
    ...session,
    room,
    phase: "idle",
    reason: null,
    refusal: null,
    message: switched ? `switched to room ${room.name} by ${user}` : `carried back to the start by ${user}`,
    pose: { ...room.robot },
    map,
    memory: { ledger: ObstacleLedger.empty(map.size, map.cols), gaveUp: false },
    plan: [],
    inFlight: null,
    backing: null,
    partway: 0,
    halted: null,
    waitUntil: null,
    arrivedAt: null,
    moves: 0,
    bumps: 0,
    user: null,
    startedAt: null,
    endedAt: null,
  };
  const { col, row, facing } = room.robot;
  const effects: Effect[] = [
    {
      type: "log",
      level: "info",
      message: `${next.message ?? ""}: the robot is on (${col},${row}) facing ${facing}`,
    },
  ];
  if (log) effects.push(log);
  return { session: next, effects };
}

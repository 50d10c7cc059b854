import type { Cmd, RobotEvent } from "../../../../../shared/messages.js";
import type { RoomInfo } from "../../../../../shared/scene.js";
import type { CleanerSettings } from "../../../../../server/cleaner/session/CleanerSettings.js";
import type { Effect } from "../../../../../server/cleaner/session/Effect.js";
import {
  createSession,
  type Session,
  type Transition,
} from "../../../../../server/cleaner/session/Session.js";
import type { SessionEvent } from "../../../../../server/cleaner/session/SessionEvent.js";
import { step } from "../../../../../server/cleaner/session/step.js";
import { roomOf, SETTINGS } from "./scriptedRobot.js";

/** 3 columns, 4 rows: lanes along the columns, so the first move from (0,0) facing s is w into (0,1) */
export const ROOM: RoomInfo = roomOf(3, 4);

export const cmd = (kind: "start" | "stop", id = "c1", user = "alice"): Cmd => ({ cmd: kind, id, user });

export const ev = {
  start: (now: number, savedMap: string[] | null = null, id = "c1"): SessionEvent => ({
    type: "cmd",
    cmd: cmd("start", id),
    now,
    savedMap,
  }),
  stop: (now: number, id = "c2", user = "bob"): SessionEvent => ({
    type: "cmd",
    cmd: cmd("stop", id, user),
    now,
    savedMap: null,
  }),
  robot: (event: RobotEvent, now: number): SessionEvent => ({ type: "robot", event, now }),
  done: (seq: number, now: number): SessionEvent => ev.robot({ type: "moveDone", seq }, now),
  hit: (seq: number, now: number, elapsedMs?: number, object = "table"): SessionEvent =>
    ev.robot({ type: "collision", object, seq, ...(elapsedMs !== undefined ? { elapsedMs } : {}) }, now),
  connected: (connected: boolean, now: number): SessionEvent =>
    ev.robot({ type: "connection", connected }, now),
  temperature: (value: number, now: number): SessionEvent => ({
    type: "sensor",
    reading: { origin: "thermometer", value, ts: now },
    now,
  }),
  clock: (value: string, now: number): SessionEvent => ({
    type: "sensor",
    reading: { origin: "clock", value, ts: now },
    now,
  }),
  sonar: (origin: "sonar1" | "sonar2", distance: number | null, now: number): SessionEvent => ({
    type: "sensor",
    reading: { origin, value: { distance }, ts: now },
    now,
  }),
  lamp: (payload: "on" | "off", now: number): SessionEvent => ({ type: "lamp", payload, now }),
  tick: (now: number): SessionEvent => ({ type: "tick", now }),
};

/** Feed events in order; the last transition plus every effect on the way. */
export function feed(session: Session, events: SessionEvent[]): Transition & { all: Effect[] } {
  let out: Transition = { session, effects: [] };
  const all: Effect[] = [];
  for (const e of events) {
    out = step(out.session, e);
    all.push(...out.effects);
  }
  return { ...out, all };
}

/** A session whose START conditions all hold at time 0: connected, sonar1 sees the robot, 20 °C, 10:00. */
export function ready(settings: Partial<CleanerSettings> = {}, room: RoomInfo = ROOM): Session {
  return feed(createSession(room, { ...SETTINGS, ...settings }), [
    ev.connected(true, 0),
    ev.sonar("sonar1", 0.5, 0),
    ev.temperature(20, 0),
    ev.clock("10:00:00", 0),
  ]).session;
}

/** A session that accepted START at time `now` (readings still fresh) and sent its first move. */
export function cleaning(settings: Partial<CleanerSettings> = {}, now = 100): Session {
  return step(ready(settings), ev.start(now)).session;
}

export const movesOf = (effects: Effect[]) => effects.flatMap((e) => (e.type === "move" ? [e.move] : []));
export const typesOf = (effects: Effect[]) => effects.map((e) => e.type);

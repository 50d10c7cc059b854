import type { Cmd, Move, RobotEvent } from "../../../../../shared/messages.js";
import type { RoomInfo } from "../../../../../shared/scene.js";
import { FACING_DELTA, turnLeft, turnRight, type Cell, type Pose } from "../../../../../shared/tiles.js";
import {
  DEFAULT_CLEANER_SETTINGS,
  type CleanerSettings,
} from "../../../../../server/cleaner/session/CleanerSettings.js";
import type { GoalStrategy } from "../../../../../server/cleaner/planner/strategies/GoalStrategy.js";
import type { Effect } from "../../../../../server/cleaner/session/Effect.js";
import { createSession, type Session } from "../../../../../server/cleaner/session/Session.js";
import type { SessionEvent } from "../../../../../server/cleaner/session/SessionEvent.js";
import { step } from "../../../../../server/cleaner/session/step.js";

/**
 * A tiny scripted robot and room for session tests, pure and deterministic. The ground truth is an ASCII
 * map (`.` or `0` free, any other character an obstacle named by `names`, default "table"); `mobile` adds
 * obstacles that depend on time. Each forward move into an obstacle answers with a collision after
 * `bumpElapsedMs`, every other move with moveDone after its duration; sonar2 sees the robot on the end tile.
 * Time moves in virtual ms; a tick when the session's timer (its latest `timer` effect) is due, as the shell
 * sends it; thermometer and clock readings every second.
 */
export interface ScriptOptions {
  room: RoomInfo;
  world: string[];
  names?: Record<string, string>;
  mobile?: (cell: Cell, now: number) => string | null;
  settings?: Partial<CleanerSettings>;
  savedMap?: string[] | null;
  /** replaces the strategy the settings name (to compare variants) */
  strategy?: GoalStrategy;
  bumpElapsedMs?: number;
  /** how far into its move the robot gets before a mobile obstacle stops it (default: bumpElapsedMs) */
  mobileElapsedMs?: number;
  /** give up after this many events (a runaway session fails the test instead of hanging it) */
  maxEvents?: number;
}

export interface ScriptResult {
  session: Session;
  effects: Effect[];
  moves: Move[];
  logs: string[];
  saved: string[] | null;
  /** where the robot really is */
  truth: Pose;
  /** ground truth: one string per row, 1 where the robot has really been */
  visited: string[];
}

export const SETTINGS: CleanerSettings = { ...DEFAULT_CLEANER_SETTINGS };

export function roomOf(cols: number, rows: number, facing: Pose["facing"] = "s"): RoomInfo {
  return {
    name: `room-${cols}x${rows}`,
    cols,
    rows,
    start: { col: 0, row: 0 },
    end: { col: cols - 1, row: rows - 1 },
    robot: { col: 0, row: 0, facing },
  };
}

export const START: Cmd = { cmd: "start", id: "c1", user: "alice" };

export function runScripted(opts: ScriptOptions): ScriptResult {
  const { room, world } = opts;
  const settings = { ...SETTINGS, ...opts.settings };
  const bumpMs = opts.bumpElapsedMs ?? settings.tileMs / 2;
  let session = createSession(room, settings);
  if (opts.strategy) session = { ...session, strategy: opts.strategy };
  let now = 0;
  let truth: Pose = { ...room.robot };
  /** ms the robot stands into the tile ahead of `truth` (< 0: into the tile behind), where a bump stopped it */
  let into = 0;
  const been = Array.from({ length: room.rows }, () => Array<string>(room.cols).fill("0"));
  const enter = (c: Cell) => {
    const row = been[c.row];
    if (row && c.col >= 0 && c.col < row.length) row[c.col] = "1";
  };
  enter(truth);
  const effects: Effect[] = [];
  const moves: Move[] = [];
  let saved: string[] | null = null;
  /** the robot's answer to the move in flight, when it comes */
  const robotSide: { answer: { at: number; events: SessionEvent[] } | null } = { answer: null };
  /** when the timer the session holds is due (null: none), as CleanerService arms it */
  let timerAt: number | null = null;
  const fixedAt = (c: Cell): string | null => {
    if (c.col < 0 || c.row < 0 || c.col >= room.cols || c.row >= room.rows) return "floor-border";
    const ch = world[c.row]?.[c.col] ?? ".";
    return ch !== "." && ch !== "0" ? (opts.names?.[ch] ?? "table") : null;
  };
  const robot = (event: RobotEvent, at: number): SessionEvent => ({ type: "robot", event, now: at });
  const respond = (move: Move): void => {
    const at = now + move.ms;
    if (move.move === "h") return;
    if (move.move === "a" || move.move === "d") {
      if (into !== 0) throw new Error(`turn ${move.seq} sent with the robot ${into} ms into a tile`);
      truth = { ...truth, facing: move.move === "a" ? turnLeft(truth.facing) : turnRight(truth.facing) };
    }
    // a move back from part-way into a tile first goes back onto the robot's tile: that far, or on through
    // it to the tile beyond in one motion (driveOn's backward from part-way), never to between two tiles
    let lead = 0;
    let backOnly = false;
    if ((move.move === "s" && into > 0) || (move.move === "w" && into < 0)) {
      backOnly = move.ms <= Math.abs(into);
      if (backOnly) into += move.move === "s" ? -move.ms : move.ms;
      else if (move.ms - Math.abs(into) !== settings.tileMs)
        throw new Error(`move ${move.seq} goes ${move.ms} ms back, ${into} ms in`);
      else {
        lead = Math.abs(into);
        into = 0;
      }
    }
    if (move.move === "a" || move.move === "d" || backOnly) {
      // a turn, or a move back that ended on the robot's tile or short of it
    } else if (move.move === "s" && move.ms === 0) {
      // a backward of no time (the seed's realigning after a bump that stopped the robot on its tile)
    } else if (move.move === "w" || move.move === "s") {
      const sign = move.move === "w" ? 1 : -1;
      const { dc, dr } = FACING_DELTA[truth.facing];
      const ahead = { col: truth.col + sign * dc, row: truth.row + sign * dr };
      const fixed = fixedAt(ahead);
      const hit = fixed ?? opts.mobile?.(ahead, now) ?? null;
      if (hit !== null) {
        // the obstacle's edge is `reach` ms into the tile: from `into` the robot gets that far, no further
        const reach = fixed !== null ? bumpMs : (opts.mobileElapsedMs ?? bumpMs);
        const ms = lead + Math.max(0, reach - sign * into);
        into = sign * Math.max(sign * into, reach);
        const event = { type: "collision", object: hit, seq: move.seq, elapsedMs: ms } as const;
        robotSide.answer = { at: now + ms, events: [robot(event, now + ms)] };
        return;
      }
      if (sign * into + move.ms - lead < settings.tileMs)
        throw new Error(`move ${move.seq} (${move.ms} ms from ${into} ms in) ends between two tiles`);
      into = 0;
      truth = { ...truth, ...ahead };
      enter(truth);
    }
    const events: SessionEvent[] = [];
    if (truth.col === room.end.col && truth.row === room.end.row)
      events.push({
        type: "sensor",
        reading: { origin: "sonar2", value: { distance: 0.5 }, ts: at },
        now: at,
      });
    events.push(robot({ type: "moveDone", seq: move.seq }, at));
    robotSide.answer = { at, events };
  };
  const feed = (event: SessionEvent): void => {
    const out = step(session, event);
    session = out.session;
    for (const e of out.effects) {
      effects.push(e);
      if (e.type === "saveMap") saved = e.rows;
      if (e.type === "timer") timerAt = e.at;
      if (e.type === "move") {
        moves.push(e.move);
        respond(e.move);
      }
    }
  };
  const readings = (t: number): void => {
    feed({ type: "sensor", reading: { origin: "thermometer", value: 20, ts: t }, now: t });
    feed({ type: "sensor", reading: { origin: "clock", value: "10:00:00", ts: t }, now: t });
  };
  feed(robot({ type: "connection", connected: true }, 0));
  feed({ type: "sensor", reading: { origin: "sonar1", value: { distance: 0.5 }, ts: 0 }, now: 0 });
  readings(0);
  feed({ type: "cmd", cmd: START, now: 0, savedMap: opts.savedMap ?? null });
  let nextReading = 1000;
  for (let n = 0; n < (opts.maxEvents ?? 100_000); n++) {
    if (session.phase !== "cleaning" && session.phase !== "returning") break;
    const pending = robotSide.answer;
    const t = Math.min(pending?.at ?? Infinity, timerAt ?? Infinity, nextReading);
    now = t;
    if (pending && pending.at === t) {
      robotSide.answer = null;
      for (const e of pending.events) feed(e);
    } else if (nextReading === t) {
      nextReading += 1000;
      readings(t);
    } else {
      timerAt = null; // used up: the session asks for the next one
      feed({ type: "tick", now: t });
    }
  }
  const logs = effects.flatMap((e) => (e.type === "log" ? [e.message] : []));
  return { session, effects, moves, logs, saved, truth, visited: been.map((r) => r.join("")) };
}

import { isRunningPhase } from "../../../shared/isRunningPhase.js";
import type { MoveKind, Phase, StopReason } from "../../../shared/messages.js";
import type { RoomInfo } from "../../../shared/scene.js";
import type { Cell, Pose } from "../../../shared/tiles.js";
import { ObstacleLedger } from "../planner/ObstacleLedger.js";
import { defaultStrategy } from "../planner/strategies/default.js";
import type { GoalStrategy, StrategyMemory } from "../planner/strategies/GoalStrategy.js";
import { seedStrategy } from "../planner/strategies/seed.js";
import { TileMap } from "../planner/TileMap.js";
import type { CleanerSettings } from "./CleanerSettings.js";
import type { Effect } from "./Effect.js";
import { secondsOfDay } from "./insideWindow.js";

/** A sensor value and when the session received it (its clock, not the sensor's). */
export interface Reading<T> {
  readonly value: T;
  readonly at: number;
}

export interface Readings {
  readonly temperature: Reading<number> | null;
  readonly clock: Reading<string> | null;
  /** distance in tiles; a reading of null means the beam is empty */
  readonly sonar1: Reading<number | null> | null;
  readonly sonar2: Reading<number | null> | null;
}

/** The one move the robot is executing. */
export interface InFlight {
  readonly seq: number;
  readonly move: MoveKind;
  readonly ms: number;
  readonly sentAt: number;
}

/** Moving back onto the robot's tile after a bump, to realign with the tiles. */
export interface Backing {
  /** "s" after a bump going forward (backing up), "w" after a bump going backward */
  readonly move: "s" | "w";
  /** ms of that motion still to do */
  readonly remainingMs: number;
  /** collisions while backing up; at MAX_BACKING_TRIES the robot is lost */
  readonly failures: number;
  /** the last try was blocked: try again at the first tick from then on (null: not waiting) */
  readonly retryAt: number | null;
}

/** The whole state of the cleaner: immutable, changed only by `step`. */
export interface Session {
  readonly room: RoomInfo;
  readonly settings: CleanerSettings;
  readonly strategy: GoalStrategy;
  readonly phase: Phase;
  readonly reason: StopReason | null;
  readonly message: string | null;
  /** the last START refused since the last accepted one: every reason that held, and when (null: none) */
  readonly refusal: { readonly reasons: readonly string[]; readonly at: number } | null;
  /** where the robot is, by dead reckoning from its start pose */
  readonly pose: Pose;
  readonly map: TileMap;
  readonly memory: StrategyMemory;
  /** the tiles the current plan enters next */
  readonly plan: readonly Cell[];
  readonly inFlight: InFlight | null;
  readonly nextSeq: number;
  readonly backing: Backing | null;
  /**
   * ms the robot stands into its last forward move, where a bump stopped it and it did not back up (0: on
   * its tile): a strategy that realigns only when it must (realign "moved") waits there and resumes the
   * move for the rest of its time, or backs up this far before any other move.
   */
  readonly partway: number;
  /**
   * the move a stop cut short, until its answer says where it left the robot (settleHalted), and how far
   * into the tile ahead the robot stood when it began (ms; < 0: into the tile behind)
   */
  readonly halted: { readonly move: InFlight; readonly fromMs: number } | null;
  /** the strategy waits for a recheck back-off until then */
  readonly waitUntil: number | null;
  /** when the robot reached the end tile, waiting for sonar2 (R-End) */
  readonly arrivedAt: number | null;
  readonly readings: Readings;
  readonly lamp: "on" | "off" | "unknown";
  readonly robotConnected: boolean;
  /** moves sent this run */
  readonly moves: number;
  readonly bumps: number;
  readonly user: string | null;
  readonly startedAt: number | null;
  readonly endedAt: number | null;
}

/** What `step` returns: the next session and the effects for the shell to run, in order. */
export interface Transition {
  session: Session;
  effects: Effect[];
}

export function isRunning(session: Session): boolean {
  return isRunningPhase(session.phase);
}

function checkSettings(s: CleanerSettings): void {
  secondsOfDay(s.window.from);
  secondsOfDay(s.window.to);
  const { startDistance, sensorTimeoutMs, tileMs, turnMs, moveTimeoutMs } = s;
  for (const [name, v] of Object.entries({ startDistance, sensorTimeoutMs, tileMs, turnMs, moveTimeoutMs }))
    if (!(v > 0) || !Number.isFinite(v))
      throw new RangeError(`cleaner setting ${name} must be > 0, got ${v}`);
  if (!Number.isFinite(s.maxTemperature))
    throw new RangeError("cleaner setting maxTemperature must be a number");
}

function strategyFor(settings: CleanerSettings): GoalStrategy {
  if (settings.strategy === "seed") return seedStrategy();
  return defaultStrategy({
    tileMs: settings.tileMs,
    ...(settings.maxRechecks !== undefined ? { maxRechecks: settings.maxRechecks } : {}),
    ...(settings.recheckBackoffMs !== undefined ? { recheckBackoffMs: settings.recheckBackoffMs } : {}),
    ...(settings.reverseIntoUnknown !== undefined ? { reverseIntoUnknown: settings.reverseIntoUnknown } : {}),
  });
}

/** A fresh session, idle, with the robot at the room's initial pose. */
export function createSession(room: RoomInfo, settings: CleanerSettings): Session {
  checkSettings(settings);
  const map = TileMap.empty(room.cols, room.rows);
  for (const [name, c] of Object.entries({ robot: room.robot, start: room.start, end: room.end }))
    if (!map.contains(c)) throw new RangeError(`the room's ${name} (${c.col},${c.row}) is outside it`);
  return {
    room,
    settings,
    strategy: strategyFor(settings),
    phase: "idle",
    reason: null,
    message: null,
    refusal: null,
    pose: { ...room.robot },
    map,
    memory: { ledger: ObstacleLedger.empty(map.size, map.cols), gaveUp: false },
    plan: [],
    inFlight: null,
    nextSeq: 0,
    backing: null,
    partway: 0,
    halted: null,
    waitUntil: null,
    arrivedAt: null,
    readings: { temperature: null, clock: null, sonar1: null, sonar2: null },
    lamp: "unknown",
    robotConnected: false,
    moves: 0,
    bumps: 0,
    user: null,
    startedAt: null,
    endedAt: null,
  };
}

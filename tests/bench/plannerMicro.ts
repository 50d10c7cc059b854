import type { Move, RobotEvent } from "../../shared/messages.js";
import { roomInfo, type Scene } from "../../shared/scene.js";
import { FACING_DELTA } from "../../shared/tiles.js";
import {
  DEFAULT_CLEANER_SETTINGS,
  type CleanerSettings,
} from "../../server/cleaner/session/CleanerSettings.js";
import { createSession, step, type Session, type SessionEvent } from "../../server/cleaner/session/index.js";
import { countCleaned, reachableTiles } from "../../server/tools/groundTruth.js";
import { percentile, type PlannerTimings } from "../../server/tools/runSimulation.js";
import type { SimEvent, WorldCommand } from "../../sim/simTypes.js";
import { World } from "../../sim/World.js";
import type { RobotState } from "../../shared/state.js";
import { toRobotState } from "../../server/cleaner/session/toRobotState.js";

export interface MicroResult {
  outcome: string;
  moves: number;
  bumps: number;
  /** ground truth: reachable tiles of the scene, and how many the robot's centre entered */
  cells: { reachable: number; cleaned: number };
  simTimeMs: number;
  wallTimeMs: number;
  planner: PlannerTimings;
  /** whether the run hit `maxMoves` before its end */
  capped: boolean;
  /** collisions per object name, as the World reported them */
  bumpsByObject: Record<string, number>;
  /**
   * per object name, the bumps of a tile that object had already been bumped at (rechecks: each tile's
   * first bump is discovery, every later one a recheck)
   */
  rechecksByObject: Record<string, number>;
  /** every move of the run by what it did (the seven add up to `moves`), and how many came after the last new tile */
  moveKinds: MoveKinds;
}

/**
 * What each move did: a translation onto a tile the robot had not entered before, or over one it had (a
 * resumed move too); a turn; a failed translation (a bump) into an object met for the first time, into a tile
 * of an object met before, or into a tile that object was already bumped at (a recheck); a move back onto the
 * robot's own tile after a bump (a back-up, blocked or not).
 */
export interface MoveKinds {
  newTile: number;
  overCleaned: number;
  turn: number;
  firstBumpOfObject: number;
  firstBumpOfTile: number;
  recheck: number;
  backUp: number;
  /** the moves after the last one onto a new tile (the way to the end-point and what it met) */
  afterLastNewTile: number;
}

const KIND: Record<Exclude<Move["move"], "h">, WorldCommand["kind"]> = {
  w: "forward",
  s: "backward",
  a: "turnLeft",
  d: "turnRight",
};

/**
 * The planner micro-benchmark: the pure session (`step`, planner inside) against the pure World, with no
 * broker, sockets or clock in between, so a 200×200 room runs in seconds and each planning step can be
 * timed alone. The World's events are what the robot adapter would turn into ddr/{robot}/event and sonar
 * readings; thermometer and clock readings come every second, the cleaner's tick every 250 ms, as in
 * the system. Every step that sends a move is timed (the same rule as `npm run simulate`).
 */
export function runPlannerMicro(
  scene: Scene,
  strategy: "default" | "seed",
  maxMoves = Number.POSITIVE_INFINITY,
  /** the saved map START loads (rows of 0 and x), as `npm run simulate -- --map` gives it; null: none */
  savedMap: string[] | null = null,
  /** settings other than the defaults (a 2018 scene's START_DISTANCE) */
  settings: Partial<CleanerSettings> = {},
  /** told the state the cleaner would publish, after each step of the loop and at the end (bench:timeleft) */
  onState?: (state: RobotState) => void,
): MicroResult {
  const began = performance.now();
  const world = new World(scene);
  let session: Session = createSession(roomInfo(scene), {
    ...DEFAULT_CLEANER_SETTINGS,
    ...settings,
    strategy,
  });
  const samples: number[] = [];
  const bumpsByObject: Record<string, number> = {};
  const rechecksByObject: Record<string, number> = {};
  const bumpedTiles = new Set<string>();
  const kinds: MoveKinds = {
    newTile: 0,
    overCleaned: 0,
    turn: 0,
    firstBumpOfObject: 0,
    firstBumpOfTile: 0,
    recheck: 0,
    backUp: 0,
    afterLastNewTile: 0,
  };
  const metObjects = new Set<string>();
  const entered = new Set<string>([`${scene.robot.col},${scene.robot.row}`]);
  // per move in flight: whether it was a back-up (the session was backing when it sent it)
  const backUps = new Map<number, boolean>();
  const count = (kind: Exclude<keyof MoveKinds, "afterLastNewTile">): void => {
    kinds[kind]++;
    kinds.afterLastNewTile = kind === "newTile" ? 0 : kinds.afterLastNewTile + 1;
  };
  let moves = 0;
  let now = 0;
  let pending: Move[] = [];
  const feed = (event: SessionEvent): void => {
    const t0 = performance.now();
    const out = step(session, event);
    const ms = performance.now() - t0;
    session = out.session;
    const sent = out.effects.flatMap((e) => (e.type === "move" ? [e.move] : []));
    for (const m of sent) if (m.move !== "h") backUps.set(m.seq, session.backing !== null);
    if (sent.length > 0) samples.push(ms);
    pending.push(...sent);
  };
  // the tile a translation bumped into: next to the tile the robot stands on, ahead or behind
  const countRecheck = (object: string, sign: number, seq: number | undefined): void => {
    const { dc, dr } = FACING_DELTA[session.pose.facing];
    const key = `${object} ${session.pose.col + sign * dc},${session.pose.row + sign * dr}`;
    const again = bumpedTiles.has(key);
    if (again) rechecksByObject[object] = (rechecksByObject[object] ?? 0) + 1;
    bumpedTiles.add(key);
    if (seq === undefined || !backUps.has(seq)) return;
    count(
      backUps.get(seq) === true
        ? "backUp"
        : again
          ? "recheck"
          : metObjects.has(object)
            ? "firstBumpOfTile"
            : "firstBumpOfObject",
    );
    backUps.delete(seq);
    metObjects.add(object);
  };
  const countDone = (e: Extract<SimEvent, { type: "moveDone" }>): void => {
    if (e.id === undefined || !backUps.has(e.id)) return;
    const backUp = backUps.get(e.id) === true;
    backUps.delete(e.id);
    if (e.kind === "turnLeft" || e.kind === "turnRight") return count("turn");
    if (backUp) return count("backUp");
    const { col, row } = world.pose();
    const tile = `${col},${row}`;
    count(entered.has(tile) ? "overCleaned" : "newTile");
    entered.add(tile);
  };
  const robot = (event: RobotEvent, at: number): SessionEvent => ({ type: "robot", event, now: at });
  const fromWorld = (e: SimEvent): SessionEvent | null => {
    switch (e.type) {
      case "moveDone":
        countDone(e);
        return e.id === undefined ? null : robot({ type: "moveDone", seq: e.id }, e.at);
      case "collision":
        bumpsByObject[e.objectName] = (bumpsByObject[e.objectName] ?? 0) + 1;
        countRecheck(e.objectName, e.kind === "forward" ? 1 : -1, e.id);
        return robot(
          {
            type: "collision",
            object: e.objectName,
            ...(e.id !== undefined ? { seq: e.id } : {}),
            elapsedMs: e.elapsedMs,
          },
          e.at,
        );
      case "sonar":
        if (e.name !== "sonar1" && e.name !== "sonar2") return null;
        return {
          type: "sensor",
          reading: { origin: e.name, value: { distance: e.distance }, ts: Math.round(e.at) },
          now: e.at,
        };
      case "ignored":
        return null;
    }
  };
  const readings = (t: number): void => {
    feed({ type: "sensor", reading: { origin: "thermometer", value: 21.5, ts: t }, now: t });
    feed({ type: "sensor", reading: { origin: "clock", value: "10:00:00", ts: t }, now: t });
  };
  feed(robot({ type: "connection", connected: true }, 0));
  for (const s of world.sonarState())
    if (s.name === "sonar1" || s.name === "sonar2")
      feed({ type: "sensor", reading: { origin: s.name, value: { distance: s.distance }, ts: 0 }, now: 0 });
  readings(0);
  feed({ type: "cmd", cmd: { cmd: "start", id: "bench", user: "bench" }, now: 0, savedMap });
  let nextTick = 250;
  let nextReading = 1000;
  const running = () => session.phase === "cleaning" || session.phase === "returning";
  while (running() && moves < maxMoves) {
    const out = pending;
    pending = [];
    for (const m of out) {
      world.command(
        m.move === "h" ? { kind: "halt", id: m.seq } : { kind: KIND[m.move], ms: m.ms, id: m.seq },
        now,
      );
      if (m.move !== "h") moves++;
    }
    const end = world.motionEndsAt();
    const t = Math.min(end ?? Number.POSITIVE_INFINITY, nextTick, nextReading);
    now = t;
    for (const e of world.advanceTo(t)) {
      const event = fromWorld(e);
      if (event) feed({ ...event, now: Math.max(event.now, 0) });
    }
    if (!running()) break;
    if (t === nextReading) {
      nextReading += 1000;
      readings(t);
    }
    if (t === nextTick) {
      nextTick += 250;
      feed({ type: "tick", now: t });
    }
    onState?.(toRobotState(session, "bench", now));
  }
  onState?.(toRobotState(session, "bench", now));
  const sorted = samples.sort((a, b) => a - b);
  const round = (v: number) => Math.round(v * 1000) / 1000;
  const reachable = reachableTiles(scene);
  return {
    outcome: running() ? "unfinished" : session.phase,
    moves,
    bumps: session.bumps,
    cells: { reachable: reachable.count, cleaned: countCleaned(reachable.rows, world.visitedGrid()) },
    simTimeMs: now,
    wallTimeMs: Math.round(performance.now() - began),
    planner: {
      calls: sorted.length,
      meanMs: round(sorted.reduce((a, b) => a + b, 0) / Math.max(1, sorted.length)),
      p99Ms: round(percentile(sorted, 0.99)),
      maxMs: round(sorted[sorted.length - 1] ?? 0),
    },
    capped: running(),
    bumpsByObject,
    rechecksByObject,
    moveKinds: kinds,
  };
}

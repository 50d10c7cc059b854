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
  let moves = 0;
  let now = 0;
  let pending: Move[] = [];
  const feed = (event: SessionEvent): void => {
    const t0 = performance.now();
    const out = step(session, event);
    const ms = performance.now() - t0;
    session = out.session;
    const sent = out.effects.flatMap((e) => (e.type === "move" ? [e.move] : []));
    if (sent.length > 0) samples.push(ms);
    pending.push(...sent);
  };
  // the tile a translation bumped into: next to the tile the robot stands on, ahead or behind
  const countRecheck = (object: string, sign: number): void => {
    const { dc, dr } = FACING_DELTA[session.pose.facing];
    const key = `${object} ${session.pose.col + sign * dc},${session.pose.row + sign * dr}`;
    if (bumpedTiles.has(key)) rechecksByObject[object] = (rechecksByObject[object] ?? 0) + 1;
    bumpedTiles.add(key);
  };
  const robot = (event: RobotEvent, at: number): SessionEvent => ({ type: "robot", event, now: at });
  const fromWorld = (e: SimEvent): SessionEvent | null => {
    switch (e.type) {
      case "moveDone":
        return e.id === undefined ? null : robot({ type: "moveDone", seq: e.id }, e.at);
      case "collision":
        bumpsByObject[e.objectName] = (bumpsByObject[e.objectName] ?? 0) + 1;
        countRecheck(e.objectName, e.kind === "forward" ? 1 : -1);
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
  }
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
  };
}

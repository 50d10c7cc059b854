import { performance } from "node:perf_hooks";
import type { StartReply } from "../../shared/api.js";
import type { RobotState } from "../../shared/state.js";
import { topics } from "../../shared/topics.js";
import type { SimRunner } from "../../sim/SimRunner.js";
import { startTestSystem, TEST_PASSWORD, type TestSystem } from "../helpers/testSystem.js";
import { trackBuses } from "./busTracker.js";
import { mb, probeProblems, requireGc, takeProbe, type Probe } from "./probe.js";

/**
 * A hallway (12×3 tiles) with a rolling ball and a walking cat; sonar1 looks along row 0 from the dock at
 * (0,0), so START_DISTANCE 12 accepts a START wherever the robot stands in row 0, and the end-point (11,0)
 * is in row 0 too. Three rows make the robot come back to row 0 every couple of lanes: a STOP every few
 * seconds always leaves it where the next START is allowed (R-Start), without carrying it around.
 */
export const SOAK_SCENE = "tests/soak/scenes/hallway-12x3.json";

export interface SoakOptions {
  /** simulated ms in all, warm-up included */
  simMs: number;
  /** simulated ms before the first probe (JIT, caches and pools settle) */
  warmupMs: number;
  /** a run lasts at least this long before it is stopped (sim ms; default 3000) */
  minRunMs?: number;
  /** how long the robot stays stopped before the next START (sim ms; default 2000) */
  pauseMs?: number;
  /** every n-th run is left to end by itself (done: the map saved, loaded by the next; default 8) */
  toEndEvery?: number;
  /** told one line now and then */
  onProgress?: (line: string) => void;
}

export interface SoakCounts {
  starts: number;
  refused: number;
  /** STOPs pressed */
  stops: number;
  /** runs that ended by themselves, by phase/reason: done, stopped:obstacle, … */
  ended: Record<string, number>;
  /** collisions the adapter reported, by object */
  collisions: Record<string, number>;
  moves: number;
  /** MQTT publishes by this process's components during the soak */
  mqttPublishes: number;
  /** frames over the sim's TCP link, both ways */
  simFrames: number;
}

export interface SoakReport {
  simMs: number;
  wallMs: number;
  warm: Probe;
  end: Probe;
  counts: SoakCounts;
  /** heap after GC every 5 sim minutes after the warm-up: [sim minute, MB] (a leak climbs steadily) */
  heapTrend: Array<[number, number]>;
  /** empty when the soak passed */
  problems: string[];
}

/** The robot is exactly on a tile centre and square to the walls: at rest, or a move just began. */
export function onTileCentre(sim: SimRunner): boolean {
  const p = sim.world.pose();
  const whole = (v: number) => Math.abs(v - Math.round(v)) < 1e-9;
  return whole(p.x - 0.5) && whole(p.y - 0.5) && whole(p.heading / 90);
}

/** sonar1 sees the robot: a START is allowed there (the soak's START_DISTANCE takes in the whole row). */
export function sonar1Sees(sim: SimRunner): boolean {
  return (sim.world.sonarState().find((s) => s.name === "sonar1")?.distance ?? null) !== null;
}

const ended = (s: RobotState) => s.phase === "done" || s.phase === "stopped";

/**
 * The whole system (broker, console, cleaner, blinker, devices with the mock Hue bridge, robot adapter,
 * sim) on the virtual clock with the product's timings, driven like a restless user: START through the
 * REST API, STOP a few seconds later, START again, for `simMs` of simulated time. Probes the process after
 * the warm-up and at the end, both times in the same situation (robot stopped, system quiet), and reports
 * what grew.
 *
 * A STOP is pressed only when the robot is on a tile centre (a move has just ended) in sonar1's beam: the
 * next START needs sonar1 to see the robot, and the cleaner's dead reckoning counts whole moves only, so a
 * robot halted between two tiles would no longer be where the cleaner believes it is (see the report).
 */
export async function runSoak(opts: SoakOptions): Promise<SoakReport> {
  const gc = requireGc();
  const minRunMs = opts.minRunMs ?? 3000;
  const pauseMs = opts.pauseMs ?? 2000;
  const toEndEvery = opts.toEndEvery ?? 8;
  if (!(opts.warmupMs > 0 && opts.simMs > opts.warmupMs))
    throw new RangeError(`simMs (${opts.simMs}) must be more than warmupMs (${opts.warmupMs}) > 0`);
  const buses = trackBuses();
  let t: TestSystem | null = null;
  try {
    t = await startTestSystem({ scene: SOAK_SCENE, startDistance: 12 });
    const sys = t;
    const sim = sys.system.sim;
    if (!sim) throw new Error("the soak's system runs no sim");
    const robot = sys.system.config.robotId;
    const counts: SoakCounts = {
      starts: 0,
      refused: 0,
      stops: 0,
      ended: {},
      collisions: {},
      moves: 0,
      mqttPublishes: 0,
      simFrames: 0,
    };
    const watch = await sys.system.connectBus("soak");
    await watch.subscribe(topics.event(robot), (e) => {
      if (e.type === "collision") counts.collisions[e.object] = (counts.collisions[e.object] ?? 0) + 1;
    });
    if ((await sys.api.login("admin", TEST_PASSWORD)).status !== 200) throw new Error("login failed");
    const latest = () => sys.latest(robot);
    await sys.runUntil(
      () => {
        try {
          const { robotConnected, conditions } = latest();
          return robotConnected && conditions.sonar1 !== null && conditions.temperature !== null;
        } catch {
          return false; // no state yet
        }
      },
      { what: "the robot connected and seen by sonar1, the thermometer heard" },
    );

    const command = async (cmd: "start" | "stop") =>
      sys.api.json<StartReply>("POST", `/api/robots/${robot}/${cmd}`);
    /** One run: START, then STOP once it may be stopped (or let it end), then the pause. */
    const cycle = async (run: number) => {
      counts.starts++;
      const start = await command("start");
      if (start.status !== 202) {
        counts.refused++;
        opts.onProgress?.(`START refused (${start.status}): ${start.body.reason ?? "?"}`);
      } else {
        const startedAt = sys.clock.now();
        const toEnd = run % toEndEvery === toEndEvery - 1;
        await sys.runUntil(
          () => {
            const s = latest();
            if (s.startedAt !== null && s.startedAt >= startedAt && ended(s)) return true;
            return !toEnd && sys.clock.now() - startedAt >= minRunMs && onTileCentre(sim) && sonar1Sees(sim);
          },
          { maxSimMs: 10 * 60_000, what: "a moment to press STOP (robot on a tile in sonar1's beam)" },
        );
        const s = latest();
        if (ended(s) && s.startedAt !== null && s.startedAt >= startedAt) {
          const key = s.phase === "done" ? "done" : `stopped:${s.reason ?? "?"}`;
          counts.ended[key] = (counts.ended[key] ?? 0) + 1;
        } else {
          const stop = await command("stop");
          if (stop.status !== 202) throw new Error(`STOP answered ${stop.status}`);
          counts.stops++;
          await sys.runUntil(() => latest().phase === "stopped", { what: "stopped after STOP" });
        }
        counts.moves += latest().moves; // the run's own count (a new run starts at 0)
      }
      await sys.runFor(pauseMs);
    };

    const wall0 = performance.now();
    const inFlight = sys.system.inFlight;
    const published0 = inFlight.published;
    const frames0 = inFlight.simIn + inFlight.simOut;
    let run = 0;
    while (sys.clock.now() < opts.warmupMs) await cycle(run++);
    /** Both probes right after a request, so the console's keep-alive connection is there both times. */
    const probe = async () => {
      await sys.api.json("GET", `/api/robots/${robot}`);
      await sys.settle();
      return takeProbe({ clock: sys.clock, sim, buses }, gc);
    };
    const warm = await probe();
    opts.onProgress?.(`warm-up done at ${Math.round(warm.simMs / 1000)} s of sim time`);
    const heapTrend: SoakReport["heapTrend"] = [];
    const trendPoint = (p: Probe) => heapTrend.push([Math.round(p.simMs / 60_000), p.heapUsed / 2 ** 20]);
    trendPoint(warm);
    let nextReport = sys.clock.now() + 5 * 60_000;
    while (sys.clock.now() < opts.simMs) {
      await cycle(run++);
      if (sys.clock.now() >= nextReport) {
        nextReport += 5 * 60_000;
        const point = await probe();
        trendPoint(point);
        const minutes = (point.simMs / 60_000).toFixed(0);
        const wall = ((performance.now() - wall0) / 1000).toFixed(0);
        opts.onProgress?.(
          `${minutes} min of sim time, ${counts.starts} STARTs, heap ${mb(point.heapUsed)} MB, ${wall} s of wall time`,
        );
      }
    }
    const end = await probe();
    trendPoint(end);
    counts.mqttPublishes = inFlight.published - published0;
    counts.simFrames = inFlight.simIn + inFlight.simOut - frames0;
    const problems = probeProblems(warm, end, { heapGrowth: 0.1 });
    const minutes = (end.simMs - warm.simMs) / 60_000;
    const accepted = counts.starts - counts.refused;
    // (a cycle ends when the route brings the robot into sonar1's beam, so how many fit a minute depends on
    // the route: 19 in 8 minutes before the cleaner waited for moving objects instead of bumping them, 16
    // since; a START refused or a run hung gives far fewer)
    if (accepted < 1.5 * minutes)
      problems.push(
        `only ${accepted} STARTs accepted in ${minutes.toFixed(1)} sim minutes: the soak did not exercise the system`,
      );
    return { simMs: end.simMs, wallMs: performance.now() - wall0, warm, end, counts, heapTrend, problems };
  } finally {
    await t?.stop();
    buses.restore();
  }
}

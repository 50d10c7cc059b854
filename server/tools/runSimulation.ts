import { randomBytes } from "node:crypto";
import { mkdir, mkdtemp, readFile, rm, stat, writeFile } from "node:fs/promises";
import os from "node:os";
import path from "node:path";
import { VirtualClock } from "../../shared/clock.js";
import { silentLogger } from "../../shared/logger.js";
import { CmdSchema, type CmdReply } from "../../shared/messages.js";
import type { Scene } from "../../shared/scene.js";
import type { RobotState } from "../../shared/state.js";
import { describeZodError } from "../../shared/validation.js";
import { topics } from "../../shared/topics.js";
import { loadSceneFile } from "../../sim/sceneLoader.js";
import type { RunFile } from "../../shared/runFile.js";
import { SavedMapSchema, type SavedMap } from "../cleaner/MapStore.js";
import { RunRecorder } from "../replay/RunRecorder.js";
import type { Config } from "../config.js";
import { startSystem } from "../system.js";
import { countCleaned, reachableTiles } from "./groundTruth.js";
import { VirtualTimeDriver } from "./VirtualTimeDriver.js";

export type MapChoice =
  /** a fresh, empty MAPS_DIR: the run may save its map there */
  | { kind: "fresh" }
  /** USE_MAP=false: no map loaded, none saved */
  | { kind: "none" }
  /** preload this map file (copied into the fresh MAPS_DIR as {room}.json) */
  | { kind: "file"; file: string };

export interface SimulationOptions {
  /** a scene file (ours, or a 2018 sceneConfig.js) */
  scene: string;
  strategy?: "default" | "seed";
  map?: MapChoice;
  /** give up after this much sim time from START; default: 5 s per tile of the room, 30 min to 12 h */
  maxSimMs?: number;
  /** the sim's tick (snapshots, collision reports), ms of sim time; default 250 */
  simTickMs?: number;
  /** more configuration (BLINK_MS, TEMPERATURE, …); the simulation's own keys win */
  config?: Partial<Config>;
  /** record the run (docs/replay.md): told the run file once the run has ended (not for a refused START) */
  onRecording?: (file: RunFile) => void;
  /** wall-clock ms (epoch) for a recording's recordedAt; default 0 */
  wallNow?: () => number;
  /** every state the cleaner publishes, in order (e.g. to check the console's time-left estimate) */
  onState?: (state: RobotState) => void;
}

export interface MoveCounts {
  forward: number;
  backward: number;
  turnLeft: number;
  turnRight: number;
  /** the four above; the halt a stop sends is not a move */
  total: number;
}

export interface PlannerTimings {
  /** session steps that sent a move: the planner ran in them (a bump's back-up, a stop's halt too) */
  calls: number;
  meanMs: number;
  p99Ms: number;
  maxMs: number;
}

/** What `npm run simulate -- --json` prints: the exact shape of issue 4. */
export interface SimulationResult {
  scene: string;
  strategy: "default" | "seed";
  /** refused: START was refused (reason: why); unfinished: the sim-time cap came first */
  outcome: "done" | "stopped" | "refused" | "unfinished";
  /** a StopReason when stopped; the refusal sentence when refused; the cap when unfinished */
  reason: string | null;
  moves: MoveCounts;
  /** collisions the robot reported */
  bumps: number;
  /** ground truth: free tiles reachable from the start in the real scene, and how many the robot entered */
  cells: { reachable: number; cleaned: number };
  /** ground truth: `1` where the robot's centre entered the tile */
  visitedGrid: string[];
  /** what the cleaner believed at the end (0, 1, x, t, p) */
  map: string[];
  /** this run wrote MAPS_DIR/{room}.json (the cleaner's own decision, reported as it happened) */
  mapSaved: boolean;
  /** sim time from START to the end of the run */
  simTimeMs: number;
  /** real time of the whole simulation, boot included */
  wallTimeMs: number;
  planner: PlannerTimings;
}

/** A bad option of the caller (not of the run): the CLI maps it to exit code 2. */
export class SimulationInputError extends Error {
  constructor(
    readonly flag: string,
    message: string,
  ) {
    super(message);
    this.name = "SimulationInputError";
  }
}

const HOUR = 3_600_000;

/**
 * Timing tuned for speed, not meaning. The sim ticks every 250 ms instead of 50 (fewer snapshots; a
 * collision is noticed up to a tick later, the robot standing still meanwhile; motion ends stay exact).
 * No snapshot goes out per tick: no console runs, so no browser can watch them, and they were 2,184 retained
 * publishes of 840 bytes in the 20x20 run (15 % of its CPU time) that the broker stored for nobody.
 * The lamp blinks every 2 minutes instead of 0.5 s: a blink costs four messages and a Hue HTTP request
 * through axios and the mock bridge, and the lamp is no part of a run's result. At 5 s the 20x20 run spent
 * a sixth of its wall time on the lamp; at 30 s (about 20 requests) still about a tenth of its CPU time,
 * against runs with no blink at all side by side. At 2 minutes the lamp goes on at START, blinks four times
 * in that room and goes off at the end.
 */
const SIMULATION_SIM_TICK_MS = 250;
const SIMULATION_BLINK_MS = 120_000;

/**
 * One quiet event-loop turn before virtual time moves on, not the driver's default three. In this system
 * (broker, sim, devices, cleaner, robot adapter, the recorder if asked; no console, no browser) all the work
 * that spans turns is counted in InFlightCounter: an MQTT publish until the broker has routed it, a delivery
 * until its client has read it (aedes counts it before the turn it writes it in), sim frames both ways, the
 * cleaner's event queue (its map load and save and its run journal are inside it), the Hue client's
 * requests, the thermometer's and the recorder's queues. Nothing in them waits during a run on what is not
 * counted (acknowledgements). The two extra turns are the tests' margin for consoles and browsers; here they
 * were 6,500 of the 20x20 run's 22,400 turns, and 61 runs (11 scenes, both strategies, with a map, recorded
 * or not) gave the same moves, states, grids, maps and recordings with one.
 */
const SIMULATION_QUIET_TURNS = 1;

/** A move's letter as counted in MoveCounts; a halt is not a move. */
const MOVE_KEYS = { w: "forward", s: "backward", a: "turnLeft", d: "turnRight", h: null } as const;

export function percentile(sorted: readonly number[], p: number): number {
  if (sorted.length === 0) return 0;
  const rank = Math.min(sorted.length - 1, Math.max(0, Math.ceil(p * sorted.length) - 1));
  return sorted[rank] ?? 0;
}

function timings(samples: number[]): PlannerTimings {
  const sorted = [...samples].sort((a, b) => a - b);
  const round = (v: number) => Math.round(v * 1000) / 1000;
  const sum = sorted.reduce((s, v) => s + v, 0);
  return {
    calls: sorted.length,
    meanMs: round(sorted.length ? sum / sorted.length : 0),
    p99Ms: round(percentile(sorted, 0.99)),
    maxMs: round(sorted[sorted.length - 1] ?? 0),
  };
}

async function fileIdentity(file: string): Promise<string | null> {
  try {
    const s = await stat(file);
    return `${s.ino}:${s.mtimeMs}:${s.size}`;
  } catch {
    return null;
  }
}

/**
 * Check a map file the way the cleaner will read it and put it where the run's MAPS_DIR has it: a wrong
 * file is the caller's mistake, not a silently ignored "corrupt map" in the run.
 */
async function preloadMap(file: string, scene: Scene, target: string): Promise<void> {
  const fail = (why: string): never => {
    throw new SimulationInputError("--map", `${file}: ${why}`);
  };
  let text = "";
  try {
    text = await readFile(path.resolve(file), "utf8");
  } catch (err) {
    fail(`cannot be read (${(err as NodeJS.ErrnoException).code ?? (err as Error).message})`);
  }
  let data: unknown;
  try {
    data = JSON.parse(text);
  } catch (err) {
    fail(`not valid JSON (${(err as Error).message})`);
  }
  const parsed = SavedMapSchema.safeParse(data);
  if (!parsed.success) fail(describeZodError(parsed.error).slice(0, 200));
  const map = parsed.data as SavedMap;
  const { cols, rows } = scene.room;
  if (map.room !== scene.name || map.cols !== cols || map.rows !== rows)
    fail(`is a map of ${map.room} ${map.cols}×${map.rows}, the scene is ${scene.name} ${cols}×${rows}`);
  await writeFile(target, text);
}

/**
 * One whole cleaning run of the real system (broker, devices, sim, robot adapter, cleaner, blinker; no
 * console) in this process on a virtual clock, as fast as the machine allows: START is published on
 * ddr/{robot}/cmd as the console would, once the cleaner sees the robot and both sensors, and the run
 * goes on to its end (done or stopped) or to the sim-time cap. Deterministic: the same options give the
 * same moves and grids.
 */
export async function runSimulation(options: SimulationOptions): Promise<SimulationResult> {
  const began = performance.now();
  const strategy = options.strategy ?? "default";
  const sceneFile = path.resolve(options.scene);
  const scene = await loadSceneFile(sceneFile).catch((err: unknown) => {
    throw new SimulationInputError("--scene", (err as Error).message);
  });
  const tiles = scene.room.cols * scene.room.rows;
  const maxSimMs = options.maxSimMs ?? Math.min(12 * HOUR, Math.max(HOUR / 2, tiles * 5000));
  const root = await mkdtemp(path.join(os.tmpdir(), "ddr-simulate-"));
  const mapsDir = path.join(root, "maps");
  const mapFile = path.join(mapsDir, `${scene.name}.json`);
  const choice = options.map ?? { kind: "fresh" };
  try {
    await mkdir(mapsDir, { recursive: true });
    if (choice.kind === "file") await preloadMap(choice.file, scene, mapFile);
    const before = await fileIdentity(mapFile);
    const clock = new VirtualClock(0);
    const overrides: Partial<Config> = {
      blinkMs: SIMULATION_BLINK_MS,
      ...options.config,
      roles: ["broker", "sim", "devices", "cleaner", "robot"],
      mqttPort: 0,
      simPort: 0,
      hueMockPort: 0,
      dataDir: path.join(root, "data"),
      mapsDir,
      scene: sceneFile,
      clockStart: "10:00",
      logLevel: "silent",
      strategy,
      useMap: choice.kind !== "none",
      // the run is recorded by onRecording's recorder, if at all, not into the throwaway DATA_DIR
      recordingsKeep: 0,
    };
    const samples: number[] = [];
    const moves: MoveCounts = { forward: 0, backward: 0, turnLeft: 0, turnRight: 0, total: 0 };
    let bumps = 0;
    let state: RobotState | null = null;
    // The run is watched inside the process, as the cleaner steps and publishes, not as another MQTT
    // subscriber: its moves, the events it was told and its states are the ones on the topics, and each
    // would otherwise cost the broker a delivery and this process a parse.
    const system = await startSystem(overrides, {
      clock,
      simTickMs: options.simTickMs ?? SIMULATION_SIM_TICK_MS,
      simSnapshots: false,
      onCleanerStep: ({ event, effects, ms }) => {
        if (event.type === "robot" && event.event.type === "collision") bumps++;
        let moved = false;
        for (const effect of effects) {
          if (effect.type !== "move") continue;
          moved = true;
          const key = MOVE_KEYS[effect.move.move];
          if (key === null) continue;
          moves[key]++;
          moves.total++;
        }
        if (moved) samples.push(ms);
      },
      onCleanerState: (s) => {
        state = s;
        options.onState?.(s);
      },
    });
    try {
      const robot = system.config.robotId;
      const sim = system.sim;
      if (!sim) throw new Error("the system runs no sim");
      const onRecording = options.onRecording;
      const recorder = onRecording
        ? new RunRecorder({
            robot,
            runner: sim,
            bus: await system.connectBus("recorder"),
            mapsDir,
            defaults: { strategy, useMap: choice.kind !== "none" },
            wallNow: options.wallNow ?? (() => 0),
            sink: (file) => Promise.resolve(onRecording(file)),
            logger: silentLogger,
          })
        : null;
      await recorder?.start();
      // its map read and its file write are work in flight too, as RecorderComponent counts them
      const unprobe = recorder ? system.inFlight.addProbe(() => recorder.pending) : null;
      const bus = await system.connectBus("simulate");
      let reply: CmdReply | null = null;
      const id = `simulate-${randomBytes(4).toString("hex")}`;
      await bus.subscribe(topics.cmdReply(robot), (r) => {
        if (r.id === id) reply = r;
      });
      const driver = new VirtualTimeDriver({
        clock,
        inFlight: system.inFlight,
        quietTurns: SIMULATION_QUIET_TURNS,
      });
      const current = (): RobotState | null => state;
      // START as soon as the cleaner knows the robot and both sensors; sonar1 reports the robot on connect,
      // so a robot it has not seen after 2 s is not at the start point (and the cleaner will say so)
      await driver.runUntil(
        () => {
          const s = current();
          const c = s?.conditions;
          if (!s?.robotConnected || c?.temperature === null || c?.clock === null) return false;
          return c?.sonar1 != null || clock.now() >= 2000;
        },
        { maxSimMs: 60_000, what: "the robot connected, the thermometer and the clock" },
      );
      await bus.publish(topics.cmd(robot), CmdSchema.parse({ cmd: "start", id, user: "simulate" }));
      const startAt = clock.now();
      const answered = (): CmdReply | null => reply;
      await driver.runUntil(() => answered() !== null, { maxSimMs: 60_000, what: "the reply to START" });
      let outcome: SimulationResult["outcome"];
      let reason: SimulationResult["reason"];
      const refusal = answered();
      if (refusal && !refusal.ok) {
        outcome = "refused";
        reason = refusal.reason ?? "refused";
      } else {
        const ended = () => ["done", "stopped"].includes(current()?.phase ?? "");
        // the cap (or a system with no timer left) is an outcome of its own, not an error
        await driver.runUntil(ended, { maxSimMs, what: "the end of the run" }).catch(() => undefined);
        const s = current();
        outcome = s?.phase === "done" ? "done" : s?.phase === "stopped" ? "stopped" : "unfinished";
        reason = outcome === "unfinished" ? `no end within ${maxSimMs} ms of sim time` : (s?.reason ?? null);
      }
      await driver.settle();
      if (outcome === "unfinished") recorder?.endOpenRun("unfinished", reason ?? "unfinished");
      await recorder?.stop();
      unprobe?.();
      const world = sim.world;
      const visitedGrid = world.visitedGrid();
      const reachable = reachableTiles(scene);
      const s = current();
      const endedAt = s?.endedAt ?? clock.now();
      const after = await fileIdentity(mapFile);
      return {
        scene: scene.name,
        strategy,
        outcome,
        reason,
        moves,
        bumps,
        cells: { reachable: reachable.count, cleaned: countCleaned(reachable.rows, visitedGrid) },
        visitedGrid,
        map: s?.map ?? [],
        mapSaved: after !== null && after !== before,
        simTimeMs: outcome === "refused" ? 0 : Math.round(endedAt - (s?.startedAt ?? startAt)),
        wallTimeMs: Math.round(performance.now() - began),
        planner: timings(samples),
      };
    } finally {
      await system.stop();
    }
  } finally {
    await rm(root, { recursive: true, force: true });
  }
}

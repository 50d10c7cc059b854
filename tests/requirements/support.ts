import { existsSync } from "node:fs";
import { cp, mkdtemp, rm } from "node:fs/promises";
import os from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { afterAll, afterEach, expect } from "vitest";
import type { StartReply } from "../../shared/api.js";
import type { Config } from "../../server/config.js";
import { countCleaned, reachableTiles, type ReachableTiles } from "../../server/tools/groundTruth.js";
import type { Cmd, LogEntry, Move, RobotEvent } from "../../shared/messages.js";
import type { Scene } from "../../shared/scene.js";
import type { RobotState } from "../../shared/state.js";
import { topics } from "../../shared/topics.js";
import { loadSceneFile } from "../../sim/sceneLoader.js";
import { BlockedTiles } from "../../sim/BlockedTiles.js";
import type { World } from "../../sim/World.js";
import {
  startTestSystem,
  TEST_PASSWORD,
  type TestSystem,
  type TestSystemOptions,
} from "../helpers/testSystem.js";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../..");

/** A scene of tests/requirements/scenes/ */
export const reqScene = (name: string) => `tests/requirements/scenes/${name}.json`;
/** A public scene (copied from ../shared/scenes into tests/bench/scenes/public/) */
export const publicScene = (name: string) => `tests/bench/scenes/public/${name}.json`;

/**
 * The requirement tests' timing. The sim ticks every 250 ms (snapshots and collision reports; motion ends
 * are exact anyway) and the lamp blinks every 5 s: R-BlinkHue tests the blinking at 500 ms; here a blink
 * would only cost messages. Everything else is the product's defaults.
 */
export const FAST: TestSystemOptions = { simTickMs: 250 };
const FAST_CONFIG: Partial<Config> = { blinkMs: 5000 };

/** Everything the system said on MQTT during a test, in order (an extra subscriber, as a console is). */
export class Recorder {
  readonly moves: Move[] = [];
  readonly events: RobotEvent[] = [];
  readonly logs: LogEntry[] = [];
  readonly states: RobotState[] = [];
  readonly cmds: Cmd[] = [];

  get collisions(): Array<Extract<RobotEvent, { type: "collision" }>> {
    return this.events.flatMap((e) => (e.type === "collision" ? [e] : []));
  }

  /** moves the robot was asked to make (not the halt a stop sends) */
  get driving(): Move[] {
    return this.moves.filter((m) => m.move !== "h");
  }

  logged(re: RegExp): LogEntry[] {
    return this.logs.filter((l) => re.test(l.message));
  }
}

export interface RequirementSystem {
  t: TestSystem;
  scene: Scene;
  rec: Recorder;
  world(): World;
  /** the robot's latest state over MQTT, or null before the first */
  now(): RobotState | null;
  /** wait until the cleaner sees the robot connected, sonar1 and (unless told) both sensors */
  ready(opts?: { sensors?: boolean }): Promise<void>;
  /** POST /api/robots/ddr/{start|stop} as the logged-in console user */
  command(cmd: "start" | "stop"): Promise<{ status: number; body: StartReply }>;
  /** START (asserting 202), then run to done or stopped */
  runToEnd(maxSimMs?: number): Promise<RobotState>;
  /** run until the published state says `phase` */
  untilPhase(phase: RobotState["phase"] | Array<RobotState["phase"]>, maxSimMs?: number): Promise<RobotState>;
  truth(): GroundTruth;
  stop(): Promise<void>;
}

export interface GroundTruth {
  reachable: ReachableTiles;
  visited: string[];
  cleaned: number;
  /** tiles a permanent static obstacle touches */
  blocked: (col: number, row: number) => boolean;
  pose: ReturnType<World["pose"]>;
}

let template: Promise<string> | null = null;

/**
 * A DATA_DIR in which the console already has its admin (and the services their secrets), made once per
 * test file by booting the system once: a system started on a copy of it skips the first start's
 * password hashing (scrypt at OWASP cost, about a second), as a product restarted on its data does.
 */
function dataTemplate(): Promise<string> {
  template ??= (async () => {
    const dir = await mkdtemp(path.join(os.tmpdir(), "ddr-req-data-"));
    const t = await startTestSystem({ dataDir: dir, roles: ["broker", "console"] });
    await t.stop();
    return dir;
  })();
  return template;
}

// Each test file (vitest isolates them) makes its own template on first use and removes it at its end.
afterAll(async () => {
  if (template) await rm(await template, { recursive: true, force: true });
  template = null;
});

/**
 * The whole system (REST → broker → cleaner → adapter → sim, devices, console) for one requirement test,
 * on a virtual clock, logged in as admin, with a Recorder on the bus.
 */
export async function startRequirementSystem(
  overrides: Partial<Config> = {},
  options: TestSystemOptions = {},
): Promise<RequirementSystem> {
  const sceneFile = overrides.scene ?? reqScene("room-4x4");
  const dataDir = await mkdtemp(path.join(os.tmpdir(), "ddr-req-"));
  await cp(await dataTemplate(), dataDir, { recursive: true });
  const t = await startTestSystem(
    { ...FAST_CONFIG, scene: sceneFile, dataDir, ...overrides },
    { ...FAST, ...options },
  );
  const scene = await loadSceneFile(path.resolve(ROOT, sceneFile));
  const rec = new Recorder();
  const bus = await t.system.connectBus("recorder");
  const robot = t.system.config.robotId;
  await bus.subscribe(topics.move(robot), (m) => rec.moves.push(m));
  await bus.subscribe(topics.event(robot), (e) => rec.events.push(e));
  await bus.subscribe(topics.log(robot), (l) => rec.logs.push(l));
  await bus.subscribe(topics.state(robot), (s) => rec.states.push(s));
  await bus.subscribe(topics.cmd(robot), (c) => rec.cmds.push(c));
  expect((await t.api.login("admin", TEST_PASSWORD)).status).toBe(200);
  const now = () => rec.states[rec.states.length - 1] ?? null;
  const world = () => {
    const w = t.system.sim?.world;
    if (!w) throw new Error("the system runs no sim");
    return w;
  };
  const untilPhase: RequirementSystem["untilPhase"] = async (phase, maxSimMs = 30 * 60_000) => {
    const phases = Array.isArray(phase) ? phase : [phase];
    await t.runUntil(() => phases.includes(now()?.phase ?? "idle"), {
      maxSimMs,
      what: `phase ${phases.join(" or ")}`,
    });
    return now() as RobotState;
  };
  const command: RequirementSystem["command"] = (cmd) =>
    t.api.json<StartReply>("POST", `/api/robots/${robot}/${cmd}`);
  return {
    t,
    scene,
    rec,
    world,
    now,
    ready: async (opts = {}) => {
      const sensors = opts.sensors ?? true;
      await t.runUntil(
        () => {
          const s = now();
          if (!s?.robotConnected || s.conditions.sonar1 === null) return false;
          return !sensors || (s.conditions.temperature !== null && s.conditions.clock !== null);
        },
        { what: "the robot connected and seen by sonar1, the sensors heard" },
      );
    },
    command,
    untilPhase,
    runToEnd: async (maxSimMs) => {
      const start = await command("start");
      expect(start, JSON.stringify(start.body)).toEqual({ status: 202, body: { accepted: true } });
      return untilPhase(["done", "stopped"], maxSimMs);
    },
    truth: () => {
      const w = world();
      const reachable = reachableTiles(scene);
      const visited = w.visitedGrid();
      const blocked = BlockedTiles.permanentIn(scene);
      return {
        reachable,
        visited,
        cleaned: countCleaned(reachable.rows, visited),
        blocked: (col, row) => blocked.has({ col, row }),
        pose: w.pose(),
      };
    },
    stop: async () => {
      await t.stop();
      await rm(dataDir, { recursive: true, force: true });
    },
  };
}

/** Every tile of `rows` (0/1 strings) that holds `ch` (and passes `where`, if given), as "col,row". */
export function tilesWith(
  rows: readonly string[],
  ch: string,
  where: (col: number, row: number) => boolean = () => true,
): string[] {
  const out: string[] = [];
  rows.forEach((row, r) =>
    [...row].forEach((c, col) => c === ch && where(col, r) && out.push(`${col},${r}`)),
  );
  return out;
}

/**
 * `startRequirementSystem` for the tests of one describe block: every system a test boots is stopped
 * after that test, also when it fails. Call it in the describe's body.
 */
export function systemPerTest(): typeof startRequirementSystem {
  const booted: RequirementSystem[] = [];
  afterEach(async () => {
    for (const s of booted.splice(0)) await s.stop();
  });
  return async (overrides, options) => {
    const s = await startRequirementSystem(overrides, options);
    booted.push(s);
    return s;
  };
}

/** START through the REST API and wait until the cleaner cleans. */
export async function startCleaning(s: RequirementSystem): Promise<void> {
  expect((await s.command("start")).status).toBe(202);
  await s.untilPhase("cleaning");
}

/**
 * After a stop: the robot stays where it halted (sim ground truth), no move follows the halt, the lamp is
 * off, the room is not clean and no map was saved.
 */
export async function expectHaltedForGood(s: RequirementSystem): Promise<void> {
  await s.t.runFor(1000);
  const pose = s.world().pose();
  const moves = s.rec.moves.length;
  await s.t.runFor(5000);
  expect(s.world().pose()).toEqual(pose);
  expect(s.rec.moves.length).toBe(moves);
  expect(s.rec.moves.at(-1)?.move).toBe("h");
  expect(s.now()?.lamp).toBe("off");
  expect(s.truth().cleaned).toBeLessThan(s.truth().reachable.count);
  expect(existsSync(path.join(s.t.mapsDir, `${s.scene.name}.json`))).toBe(false);
}

/** The roles of the system without the devices role: the test plays thermometer and clock itself. */
export const WITHOUT_DEVICES: Config["roles"] = ["broker", "console", "cleaner", "robot", "sim"];

export interface FakeDevices {
  /** the thermometer stops publishing (unplugged) */
  stopThermometer(): void;
  /** the clock stops publishing */
  stopClock(): void;
}

/**
 * A thermometer and a clock the test controls, publishing every second of virtual time on the sensor topics
 * (as the devices role does), for a system started with WITHOUT_DEVICES.
 */
export async function fakeDevices(
  sys: RequirementSystem,
  /** clock: the time of day it reads (fixed), or null for no clock at all */
  opts: { temperature?: number; clock?: string | null } = {},
): Promise<FakeDevices> {
  const bus = await sys.t.system.connectBus("fake-devices");
  const { clock } = sys.t;
  const publishTemperature = () =>
    bus.send(topics.sensor("thermometer"), {
      origin: "thermometer",
      value: opts.temperature ?? 21.5,
      ts: Math.round(clock.now()),
    });
  const publishClock = () =>
    bus.send(topics.sensor("clock"), {
      origin: "clock",
      value: opts.clock ?? "10:00:00",
      ts: Math.round(clock.now()),
    });
  publishTemperature();
  const thermometer = clock.interval(1000, publishTemperature);
  if (opts.clock !== null) publishClock();
  const wallClock = clock.interval(1000, () => opts.clock !== null && publishClock());
  return { stopThermometer: () => thermometer.cancel(), stopClock: () => wallClock.cancel() };
}

/** A Logger that keeps every line (the product logs to pino; tests read what a person would see). */
export { RecordingLogger as LogLines } from "../helpers/RecordingLogger.js";

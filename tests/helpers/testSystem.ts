import { mkdtemp, rm } from "node:fs/promises";
import os from "node:os";
import path from "node:path";
import { VirtualClock } from "../../shared/clock.js";
import type { RobotState } from "../../shared/state.js";
import type { Config } from "../../server/config.js";
import { startSystem, type System, type SystemOptions } from "../../server/system.js";
import { VirtualTimeDriver } from "../../server/tools/VirtualTimeDriver.js";
import { topicFilter } from "../../shared/topicTable.js";
import { ApiClient } from "./ApiClient.js";
import { CHEAP_SCRYPT } from "./cheapScrypt.js";

export const TEST_PASSWORD = "test-password-1";

/** Timing of the system under test (see SystemOptions): raise the ticks for fast whole runs; a logger to read. */
export type TestSystemOptions = Pick<SystemOptions, "simTickMs" | "onCleanerStep" | "logger">;

export interface TestSystem {
  system: System;
  clock: VirtualClock;
  api: ApiClient;
  dataDir: string;
  mapsDir: string;
  /** wait (real time, briefly) until no message is on its way between the components */
  settle(): Promise<void>;
  /** advance virtual time timer by timer, settling in between, until `check` holds */
  runUntil(
    check: () => boolean | Promise<boolean>,
    opts?: { maxSimMs?: number; what?: string },
  ): Promise<void>;
  /** advance virtual time by ms, settling at every timer on the way */
  runFor(ms: number): Promise<void>;
  /** the robot's state over HTTP, as a console user sees it */
  state(robot?: string): Promise<RobotState>;
  /** the robot's latest retained state over MQTT (cheap: for runUntil predicates) */
  latest(robot?: string): RobotState;
  stop(): Promise<void>;
}

/**
 * The whole system in-process on random ports with a virtual clock, logged in as admin. Virtual time moves
 * only when the system is quiet, so a run is reproducible whatever the machine's load.
 */
export async function startTestSystem(
  overrides: Partial<Config> = {},
  options: TestSystemOptions = {},
): Promise<TestSystem> {
  const root = await mkdtemp(path.join(os.tmpdir(), "ddr-test-"));
  const dataDir = path.join(root, "data");
  const mapsDir = path.join(root, "maps");
  const clock = new VirtualClock(0);
  const system = await startSystem(
    {
      port: 0,
      host: "127.0.0.1",
      mqttPort: 0,
      simPort: 0,
      hueMockPort: 0,
      dataDir,
      mapsDir,
      adminPassword: TEST_PASSWORD,
      clockStart: "10:00",
      logLevel: "silent",
      scene: "sim/scenes/empty-8x8.json",
      ...overrides,
    },
    { clock, passwordCost: CHEAP_SCRYPT, ...options },
  );
  const api = new ApiClient(system.url);
  const states = new Map<string, RobotState>();
  const watcher = await system.connectBus("test");
  await watcher.subscribe(topicFilter("state"), (s) => states.set(s.robot, s));

  const driver = new VirtualTimeDriver({ clock, inFlight: system.inFlight });
  const settle = () => driver.settle();
  const runUntil: TestSystem["runUntil"] = (check, opts) => driver.runUntil(check, opts);
  const runFor = (ms: number) => driver.runFor(ms);

  const state = async (robot = "ddr") => {
    const res = await api.json<RobotState>("GET", `/api/robots/${robot}`);
    if (res.status !== 200) throw new Error(`GET /api/robots/${robot} → ${res.status}`);
    return res.body;
  };

  const latest = (robot = "ddr") => {
    const s = states.get(robot);
    if (!s) throw new Error(`no state of robot ${robot} yet`);
    return s;
  };

  await settle();
  return {
    system,
    clock,
    api,
    dataDir,
    mapsDir,
    settle,
    runUntil,
    runFor,
    state,
    latest,
    stop: async () => {
      await system.stop();
      await rm(root, { recursive: true, force: true });
    },
  };
}

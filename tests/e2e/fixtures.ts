import fs from "node:fs/promises";
import os from "node:os";
import path from "node:path";
import { test as base, expect } from "@playwright/test";
import type { Config } from "../../server/config.js";
import { startSystem, type System } from "../../server/system.js";
import { VirtualClock } from "../../shared/clock.js";
import { CHEAP_SCRYPT } from "../helpers/cheapScrypt.js";
import { PacedTimeDriver } from "./PacedTimeDriver.js";

/** The console user the e2e system is booted with. */
export const ADMIN = { username: "admin", password: "e2e-password-1" } as const;

interface TestFixtures {
  /**
   * Which system this test runs against: tests with the same label share one (in file order, in one
   * worker). A spec that needs a fresh room (the robot on its start-point, as R-Start wants) or changes
   * what others would see sets its own label with `test.use({ systemLabel: "…" })`.
   */
  systemLabel: string;
  /** more configuration for the label's system (a small scene, a higher SIM_SPEED for a run to done) */
  systemConfig: Partial<Config>;
  /** the whole product, in this worker's process, on random ports, with fresh data and maps folders */
  system: System;
  /** the time that system runs on (hold it while a page is read in the middle of a run) */
  simTime: PacedTimeDriver;
}

interface WorkerFixtures {
  /** this worker's systems by label; one worker and one browser serve every spec file in turn */
  systems: SystemPool;
}

/** The e2e system's configuration: random ports, fresh folders, the sim 4× faster than real time. */
export function e2eConfig(dataDir: string, mapsDir: string): Partial<Config> {
  return {
    host: "127.0.0.1",
    port: 0,
    mqttPort: 0,
    simPort: 0,
    hueMockPort: 0,
    dataDir,
    mapsDir,
    adminPassword: ADMIN.password,
    simSpeed: 4,
    clockStart: "10:00",
    logLevel: "silent",
  };
}

/**
 * For a spec that runs to done: the sim 16× faster than real time, with the lamp's blink and the sim's
 * snapshots as often per wall second as at SIM_SPEED 4 (bootE2eSystem scales the sim's tick), so the page
 * gets no more messages than it can follow on a busy machine: only the run is shorter.
 */
export const FAST: Partial<Config> = { simSpeed: 16, blinkMs: 2000 };

/** The sim's snapshots per wall second (SystemOptions.simTickMs: 50 ms of clock time at SIM_SPEED 4). */
const SNAPSHOTS_PER_SECOND = 80;

/** A booted e2e system and how to take it down again (its folders go with it). */
export interface E2eSystem {
  system: System;
  time: PacedTimeDriver;
  stop(): Promise<void>;
}

/**
 * Boot the whole product in this process on random ports, with fresh data and maps folders, on a paced
 * virtual clock (PacedTimeDriver: SIM_SPEED times real time, and a busy machine cannot make a run lose its
 * robot).
 */
export async function bootE2eSystem(label: string, more: Partial<Config> = {}): Promise<E2eSystem> {
  const tmp = await fs.mkdtemp(path.join(os.tmpdir(), `ddr-e2e-${label}-`));
  const dataDir = path.join(tmp, "data");
  const mapsDir = path.join(tmp, "maps");
  await fs.mkdir(dataDir);
  await fs.mkdir(mapsDir);
  const config = { ...e2eConfig(dataDir, mapsDir), ...more };
  const speed = config.simSpeed ?? 1;
  const clock = new VirtualClock(Date.now());
  const system = await startSystem(config, {
    clock,
    passwordCost: CHEAP_SCRYPT,
    simTickMs: (1000 * speed) / SNAPSHOTS_PER_SECOND,
  });
  const driver = new PacedTimeDriver(clock, system.inFlight, speed);
  return {
    system,
    time: driver,
    stop: async () => {
      await driver.stop();
      await system.stop();
      await fs.rm(tmp, { recursive: true, force: true });
    },
  };
}

/**
 * One worker's systems. A worker runs whole spec files one after another (fullyParallel is off), so when a
 * test asks for another label than the one running, that file is over: its system is stopped before the
 * next one boots, and at most one system runs (and ticks) per worker.
 */
class SystemPool {
  private current: { label: string; config: string; booted: Promise<E2eSystem> } | null = null;

  async get(label: string, more: Partial<Config>): Promise<E2eSystem> {
    const config = JSON.stringify(more);
    if (this.current?.label === label) {
      if (this.current.config !== config)
        throw new Error(
          `systemLabel ${label} is used with two configurations: give one of them its own label`,
        );
      return this.current.booted;
    }
    await this.stop();
    const booted = bootE2eSystem(label, more);
    this.current = { label, config, booted };
    return booted;
  }

  async stop(): Promise<void> {
    const was = this.current;
    this.current = null;
    if (was) await (await was.booted).stop();
  }
}

export const test = base.extend<TestFixtures, WorkerFixtures>({
  systemLabel: ["shared", { option: true }],
  systemConfig: [{}, { option: true }],
  systems: [
    // eslint-disable-next-line no-empty-pattern -- Playwright's fixture signature: this one needs no other
    async ({}, use) => {
      const pool = new SystemPool();
      try {
        await use(pool);
      } finally {
        await pool.stop();
      }
    },
    { scope: "worker", timeout: 60_000 },
  ],
  system: async ({ systems, systemLabel, systemConfig }, use) => {
    await use((await systems.get(systemLabel, systemConfig)).system);
  },
  simTime: async ({ systems, systemLabel, systemConfig }, use) => {
    await use((await systems.get(systemLabel, systemConfig)).time);
  },
  // Every page.goto("/") goes to this test's system.
  baseURL: async ({ system }, use) => {
    await use(system.url);
  },
});

export { expect };

import fs from "node:fs/promises";
import os from "node:os";
import path from "node:path";
import { test as base, expect } from "@playwright/test";
import type { Config } from "../../server/config.js";
import { startSystem, type System } from "../../server/system.js";
import { CHEAP_SCRYPT } from "../helpers/cheapScrypt.js";

/** The console user the e2e system is booted with. */
export const ADMIN = { username: "admin", password: "e2e-password-1" } as const;

interface WorkerFixtures {
  /**
   * Which system this test runs against. Playwright gives tests with different values of a worker option
   * different workers, so a spec that needs a fresh room (the robot on its start-point, as R-Start wants)
   * sets its own label with `test.use({ systemLabel: "…" })` and gets a system of its own.
   */
  systemLabel: string;
  /** more configuration for this worker's system (a small scene, for a spec that runs to done) */
  systemConfig: Partial<Config>;
  /** the whole product, in this worker's process, on random ports, with fresh data and maps folders */
  system: System;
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

export const test = base.extend<object, WorkerFixtures>({
  systemLabel: ["shared", { scope: "worker", option: true }],
  systemConfig: [{}, { scope: "worker", option: true }],
  system: [
    async ({ systemLabel, systemConfig }, use) => {
      const tmp = await fs.mkdtemp(path.join(os.tmpdir(), `ddr-e2e-${systemLabel}-`));
      const dataDir = path.join(tmp, "data");
      const mapsDir = path.join(tmp, "maps");
      await fs.mkdir(dataDir);
      await fs.mkdir(mapsDir);
      const system = await startSystem(
        { ...e2eConfig(dataDir, mapsDir), ...systemConfig },
        { passwordCost: CHEAP_SCRYPT },
      );
      try {
        await use(system);
      } finally {
        await system.stop();
        await fs.rm(tmp, { recursive: true, force: true });
      }
    },
    { scope: "worker", timeout: 60_000 },
  ],
  // Every page.goto("/") goes to this worker's system.
  baseURL: async ({ system }, use) => {
    await use(system.url);
  },
});

export { expect };

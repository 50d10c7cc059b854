import { defineConfig } from "vitest/config";

/**
 * One project per layer so each can run alone; `vitest run` runs them all, two files at a time (vitest's
 * default on 2 cores is one). No test depends on how fast it runs: the in-process ones run on the virtual
 * clock, and the few that run processes on the real clock raise the cleaner's timeouts (MOVE_TIMEOUT_MS,
 * SENSOR_TIMEOUT_MS) far beyond a busy machine's stalls, so the two workers may share the CPU with anything.
 */
export default defineConfig({
  test: {
    maxWorkers: 2,
    projects: [
      {
        // Pure modules, no process-wide state between files: one worker runs many files without a fresh
        // module graph each (isolate: false), which was most of a unit file's time.
        // 30 s, not vitest's 5 s: a unit test that plans whole rooms takes 2 s idle and 7 s at load 23, and
        // a test must pass on a busy machine (none measures time).
        test: {
          name: "unit",
          include: ["tests/unit/**/*.test.ts"],
          environment: "node",
          isolate: false,
          testTimeout: 30_000,
        },
      },
      {
        // Each file boots its own system (random ports, its own temp folders) and stops it: files share a
        // worker's module graph (isolate: false). A fresh graph per file cost ~1 s of import each, more
        // than most of these files' tests.
        test: {
          name: "integration",
          include: ["tests/integration/**/*.test.ts"],
          environment: "node",
          isolate: false,
          testTimeout: 60_000,
          hookTimeout: 60_000,
        },
      },
      {
        // Whole-system behaviour, one file per requirement; with the unit tests in `npm run test:quick`.
        test: {
          name: "requirements",
          include: ["tests/requirements/**/*.test.ts"],
          environment: "node",
          isolate: false,
          testTimeout: 60_000,
          hookTimeout: 60_000,
        },
      },
      {
        // Property-based fuzzing of every input boundary: a fixed seed and few runs here, many under `npm run fuzz`.
        test: {
          name: "fuzz",
          include: ["tests/fuzz/**/*.fuzz.test.ts"],
          environment: "node",
          isolate: false,
          testTimeout: 120_000,
          hookTimeout: 60_000,
        },
      },
      {
        // The soak (issue 7): 10 simulated minutes here, the full hour under `npm run soak`. Its own worker
        // process with a forced GC, so heap figures are after a full collection; isolated, so the resources
        // it counts are its own file's, never another file's leftovers.
        test: {
          name: "soak",
          include: ["tests/soak/**/*.test.ts"],
          environment: "node",
          pool: "forks",
          execArgv: ["--expose-gc"],
          testTimeout: 240_000,
          hookTimeout: 60_000,
        },
      },
    ],
  },
});

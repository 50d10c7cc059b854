import { defineConfig } from "vitest/config";

// One project per layer so each can run alone; `vitest run` runs them all.
export default defineConfig({
  test: {
    projects: [
      {
        // Pure modules, no process-wide state between files: one worker runs many files without a fresh
        // module graph each (isolate: false), which was most of a unit file's time.
        test: { name: "unit", include: ["tests/unit/**/*.test.ts"], environment: "node", isolate: false },
      },
      {
        test: {
          name: "integration",
          include: ["tests/integration/**/*.test.ts"],
          environment: "node",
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
          testTimeout: 120_000,
          hookTimeout: 60_000,
        },
      },
      {
        // The soak (issue 7): 10 simulated minutes here, the full hour under `npm run soak`. Its own worker
        // process with a forced GC, so heap figures are after a full collection.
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

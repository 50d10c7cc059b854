/**
 * `npm run test:quick`: the lint of the changed files (lintChanged.ts) and the typecheck side by side, then
 * the unit and requirement tests. The first two are one process each, so on two cores they share the
 * machine well; vitest's two workers want both cores, so it goes after them. The typecheck is incremental
 * (its build info under node_modules/.cache, quickCache.ts): a warm run parses every file again but checks
 * only what changed. `npm run typecheck` and `npm test` stay from scratch.
 *
 * Each step's output is printed whole when it ends (not interleaved), with its time; the exit code is
 * non-zero when any step fails. Vitest does not run when the lint or the typecheck failed.
 */
import { quickCache } from "./quickCache.js";
import { runStep, type Step } from "./runStep.js";

const LINT: Step = { name: "lint", cmd: "npx", args: ["tsx", "tests/tools/lintChanged.ts"] };
const TYPECHECK: Step = {
  name: "typecheck",
  cmd: "npx",
  args: ["tsc", "--noEmit", "-p", "tsconfig.json", "--incremental", "--tsBuildInfoFile", quickCache("tsc")],
};
const TESTS: Step = {
  name: "vitest",
  cmd: "npx",
  args: ["vitest", "run", "--maxWorkers", "2", "--project", "unit", "--project", "requirements"],
};

const started = performance.now();
const checks = await Promise.all([runStep("test:quick", LINT, true), runStep("test:quick", TYPECHECK, true)]);
const ok = checks.every(Boolean) && (await runStep("test:quick", TESTS, false));
const total = ((performance.now() - started) / 1000).toFixed(1);
process.stdout.write(`test:quick: ${ok ? "passed" : "FAILED"} in ${total} s\n`);
process.exit(ok ? 0 : 1);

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
import { spawn } from "node:child_process";
import { quickCache } from "./quickCache.js";

interface Step {
  name: string;
  cmd: string;
  args: string[];
}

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

/** Runs one step; its output is buffered when `buffered` (a step beside another), else passed through. */
function run(step: Step, buffered: boolean): Promise<boolean> {
  const started = performance.now();
  return new Promise((resolve) => {
    const child = spawn(step.cmd, step.args, { stdio: buffered ? ["ignore", "pipe", "pipe"] : "inherit" });
    const out: Buffer[] = [];
    let settled = false;
    child.stdout?.on("data", (b: Buffer) => out.push(b));
    child.stderr?.on("data", (b: Buffer) => out.push(b));
    const done = (ok: boolean) => {
      if (settled) return; // a spawn error may be followed by "close"
      settled = true;
      process.stdout.write(Buffer.concat(out));
      const seconds = ((performance.now() - started) / 1000).toFixed(1);
      process.stdout.write(`test:quick: ${step.name} ${ok ? "passed" : "FAILED"} in ${seconds} s\n`);
      resolve(ok);
    };
    child.on("error", (err) => {
      out.push(Buffer.from(`${err.message}\n`));
      done(false);
    });
    child.on("close", (code) => done(code === 0));
  });
}

const started = performance.now();
const checks = await Promise.all([run(LINT, true), run(TYPECHECK, true)]);
const ok = checks.every(Boolean) && (await run(TESTS, false));
const total = ((performance.now() - started) / 1000).toFixed(1);
process.stdout.write(`test:quick: ${ok ? "passed" : "FAILED"} in ${total} s\n`);
process.exit(ok ? 0 : 1);

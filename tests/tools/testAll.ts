/**
 * `npm test`: every check. First the static ones, side by side: ESLint (type-checked rules) beside Prettier
 * then the TypeScript check (each a single process, so two cores run them in the time of the longest, ESLint,
 * instead of one after the other). Then vitest (unit, integration, requirement, fuzz and soak projects, two
 * workers) and then the browser tests (`npm run test:e2e`: the client build and Playwright), each of which
 * keeps both cores busy: run beside each other or beside the lint they took as long as one after the other
 * (measured idle on this 2-core machine), so they go in turn.
 *
 * Every step runs, even after one failed, so one run reports every failure; the exit code is non-zero when
 * any failed. The static checks print their output whole when each ends; vitest's and Playwright's stream.
 */
import { runStep, runSteps, type Step } from "./runStep.js";

const npx = (name: string, ...args: string[]): Step => ({ name, cmd: "npx", args });
const ESLINT = npx("eslint", "eslint", ".");
const PRETTIER = npx("prettier", "prettier", "--check", ".");
const TYPECHECK: Step = { name: "typecheck", cmd: "npm", args: ["run", "--silent", "typecheck"] };
const VITEST = npx("vitest", "vitest", "run");
const BROWSER: Step = { name: "test:e2e", cmd: "npm", args: ["run", "--silent", "test:e2e"] };

const label = "npm test";
const started = performance.now();
const checks = await Promise.all([
  runStep(label, ESLINT, true),
  runSteps(label, [PRETTIER, TYPECHECK], true),
]);
const tests = await runStep(label, VITEST, false);
const browser = await runStep(label, BROWSER, false);
const ok = checks.every(Boolean) && tests && browser;
const minutes = ((performance.now() - started) / 60_000).toFixed(1);
process.stdout.write(`${label}: ${ok ? "passed" : "FAILED"} in ${minutes} min\n`);
process.exit(ok ? 0 : 1);

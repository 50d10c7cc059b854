/**
 * `npm test`: every check, in two phases. First vitest (unit, integration, requirement and fuzz projects),
 * whose two workers want both cores. Then the browser tests (`npm run test:e2e`: the client build and
 * Playwright) with the lint and the typecheck beside them: Playwright's systems and Chromium spend much of
 * their time waiting on their paced clocks and on each other (about 0.9 of the machine's 2 cores, measured
 * with /usr/bin/time), while `npm run lint` and `npm run typecheck` are single processes, so the second core
 * does them in the browser tests' time instead of a minute and a quarter before everything else.
 *
 * Every step runs, even after one failed, so one run reports every failure; the exit code is non-zero when
 * any failed. The browser tests' output streams; the lint and typecheck print theirs whole when each ends.
 */
import { runStep, runSteps, type Step } from "./runStep.js";

const npmRun = (script: string): Step => ({ name: script, cmd: "npm", args: ["run", "--silent", script] });
const VITEST: Step = { name: "vitest", cmd: "npx", args: ["vitest", "run"] };

const started = performance.now();
const tests = await runStep("npm test", VITEST, false);
const [browser, checks] = await Promise.all([
  runStep("npm test", npmRun("test:e2e"), false),
  runSteps("npm test", [npmRun("lint"), npmRun("typecheck")], true),
]);
const ok = tests && browser && checks;
const minutes = ((performance.now() - started) / 60_000).toFixed(1);
process.stdout.write(`npm test: ${ok ? "passed" : "FAILED"} in ${minutes} min\n`);
process.exit(ok ? 0 : 1);

/**
 * `npm run bench:timeleft`: how far the console's time-left estimate (client/src/timeLeft.ts) is from the
 * time first runs really still took, on the bench's generated rooms (pure session and World, as `npm run
 * bench` runs them: the states are the ones the cleaner would publish, on the same virtual time). For each
 * room the estimate from the last state at a quarter, half and three quarters of the run is compared with
 * the time from that state to the run's end: signed error (estimate − real) ÷ real; runs that stop before
 * done are left out (and named). It judges nothing and
 * exits 0 unless a run fails; tests/integration/timeLeftEstimate.test.ts checks the public scenes.
 *
 *   npm run bench:timeleft [-- --from N] [--to N] [--ball] [--each]
 *
 * --from/--to pick the rooms (default 1 to 100, the bench's); --ball the rooms with a ball; --each adds a
 * line per room (its three errors, %).
 */
import { parseArgs } from "node:util";
import { estimateTimeLeft } from "../../client/src/timeLeft.js";
import type { RobotState } from "../../shared/state.js";
import { percentile } from "../../server/tools/runSimulation.js";
import { generateBenchScene } from "./generatedBenchRooms.js";
import { ROOM_RANGE_OPTIONS, roomRange } from "./roomRange.js";
import { runPlannerMicro } from "./plannerMicro.js";

const POINTS = [0.25, 0.5, 0.75] as const;

const running = (s: RobotState): boolean => s.phase === "cleaning" || s.phase === "returning";

/** The signed error at each of POINTS of one finished run; null where the estimate said "estimating…". */
function errors(states: readonly RobotState[]): (number | null)[] {
  const last = states[states.length - 1];
  const startedAt = last?.startedAt ?? null;
  const endedAt = last?.endedAt ?? null;
  if (startedAt === null || endedAt === null) throw new Error("the run did not end");
  const run = states.filter((s) => s.startedAt !== null && running(s));
  return POINTS.map((point) => {
    const at = startedAt + (endedAt - startedAt) * point;
    const state = run.filter((s) => s.ts <= at).at(-1);
    const estimate = state ? estimateTimeLeft(state) : null;
    if (!state || estimate === null) return null;
    const real = endedAt - state.ts;
    return (estimate - real) / real;
  });
}

const percent = (v: number): string => `${(v * 100).toFixed(1)} %`;

function main(): void {
  const { values } = parseArgs({
    options: {
      ...ROOM_RANGE_OPTIONS,
      ball: { type: "boolean", default: false },
      each: { type: "boolean", default: false },
    },
    strict: true,
  });
  const { from, to } = roomRange(values.from, values.to);
  const byPoint: number[][] = POINTS.map(() => []);
  let unknown = 0;
  const stopped: string[] = [];
  for (let seed = from; seed <= to; seed++) {
    const scene = generateBenchScene(seed, values.ball);
    const states: RobotState[] = [];
    const run = runPlannerMicro(scene, "default", Infinity, null, {}, (s) => states.push(s));
    if (run.capped) throw new Error(`${scene.name}: the run did not end`);
    // a run that stops (the end-point walled off: the rest of the room is not reachable) ends before the
    // tiles it believed reachable are cleaned: no estimate from them can know when
    if (run.outcome !== "done") {
      stopped.push(scene.name);
      continue;
    }
    const errs = errors(states);
    errs.forEach((e, k) => (e === null ? unknown++ : byPoint[k]?.push(e)));
    if (values.each)
      process.stdout.write(`${scene.name}: ${errs.map((e) => (e === null ? "-" : percent(e))).join(", ")}\n`);
  }
  const kind = values.ball ? "ball" : "furnished";
  process.stdout.write(`\n${kind} rooms ${from}-${to}, time left: estimate − real, ÷ real\n`);
  POINTS.forEach((point, k) => {
    const errs = byPoint[k] ?? [];
    const sorted = [...errs].sort((a, b) => a - b);
    const abs = errs.map(Math.abs).sort((a, b) => a - b);
    const mean = abs.reduce((a, b) => a + b, 0) / Math.max(1, abs.length);
    process.stdout.write(
      `at ${point * 100} % of the run: mean |error| ${percent(mean)}, median ${percent(percentile(sorted, 0.5))}, ` +
        `90th percentile |error| ${percent(percentile(abs, 0.9))}, worst ${percent(abs[abs.length - 1] ?? 0)}\n`,
    );
  });
  if (unknown > 0) process.stdout.write(`("estimating…" at ${unknown} of those points)\n`);
  if (stopped.length > 0) process.stdout.write(`left out, stopped before done: ${stopped.join(", ")}\n`);
}

main();

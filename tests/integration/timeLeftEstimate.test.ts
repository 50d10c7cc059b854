import { describe, expect, it } from "vitest";
import { estimateTimeLeft } from "../../client/src/timeLeft.js";
import type { RobotState } from "../../shared/state.js";
import { runSimulation } from "../../server/tools/runSimulation.js";

const running = (s: RobotState) => s.phase === "cleaning" || s.phase === "returning";

/**
 * The dashboard's "time left" against finished runs: whole simulated runs of the public scenes (default
 * strategy, virtual clock, deterministic), every published state kept; at half the run's time the estimate
 * from that state is compared with the time the run really still took. Measured at half-way: empty 8×8
 * +2 %, fixed 8×8 +34 %, mobile 8×8 +19 % (the estimate that extrapolated the whole elapsed time, waits
 * included: +2 %, +110 %, +47 %; fixed 8×8 waits for three objects' rechecks, two of them in the first
 * half). The seed strategy's late wandering is underestimated more (about −50 %), which the estimate
 * cannot see from a state.
 */
describe("time-left estimate against finished runs", () => {
  it.each(["empty-8x8", "fixed-8x8", "mobile-8x8"])(
    "%s: 'estimating…' at first, then within 60 percent of the real remaining time at half-way",
    async (name) => {
      const states: RobotState[] = [];
      const result = await runSimulation({
        scene: `tests/bench/scenes/public/${name}.json`,
        onState: (s) => states.push(s),
      });
      expect(result.outcome).toBe("done");
      const run = states.filter((s) => s.startedAt !== null && running(s));
      const last = states[states.length - 1];
      const startedAt = last?.startedAt ?? NaN;
      const endedAt = last?.endedAt ?? NaN;
      expect(estimateTimeLeft(run[0] as RobotState), "the first state of the run").toBeNull();
      const half = startedAt + (endedAt - startedAt) / 2;
      const mid = run.filter((s) => s.ts <= half).at(-1) as RobotState;
      const estimate = estimateTimeLeft(mid);
      expect(estimate, "an estimate at half-way").not.toBeNull();
      const real = endedAt - mid.ts;
      expect(Math.abs((estimate ?? 0) - real) / real).toBeLessThan(0.6);
    },
    120_000,
  );
});

import { describe, expect, it } from "vitest";
import type { RobotState } from "../../../../shared/state.js";
import { stateToRunStep, type OpenRun, type RunStep } from "../../../../server/console/stateToRunStep.js";

const state = (phase: RobotState["phase"], startedAt: number | null): RobotState =>
  ({ phase, startedAt }) as RobotState;

const open = (runStarted: number): OpenRun => ({ id: 7, runStarted });

// [what, the open run, the state, the step]
const rows: Array<[string, OpenRun | null, RobotState, RunStep]> = [
  ["idle with no run", null, state("idle", null), { type: "none" }],
  ["a refused START leaves the phase idle", null, state("idle", null), { type: "none" }],
  ["cleaning begins a run", null, state("cleaning", 100), { type: "begin", interrupted: null }],
  ["cleaning goes on", open(100), state("cleaning", 100), { type: "progress", run: open(100) }],
  ["returning is still the run", open(100), state("returning", 100), { type: "progress", run: open(100) }],
  ["done ends it", open(100), state("done", 100), { type: "end", run: open(100), outcome: "done" }],
  ["stopped ends it", open(100), state("stopped", 100), { type: "end", run: open(100), outcome: "stopped" }],
  ["a stopped state with no open run (seen at boot)", null, state("stopped", 100), { type: "none" }],
  [
    "a new START while one is open: the old one's end was missed",
    open(100),
    state("cleaning", 900),
    { type: "begin", interrupted: open(100) },
  ],
  [
    "idle while a run is open: the cleaner restarted",
    open(100),
    state("idle", null),
    { type: "end", run: open(100), outcome: "interrupted" },
  ],
  [
    "the end of another START",
    open(100),
    state("stopped", 900),
    { type: "end", run: open(100), outcome: "interrupted" },
  ],
  ["cleaning without a start time is ignored", null, state("cleaning", null), { type: "none" }],
];

describe("stateToRunStep", () => {
  it.each(rows)("%s", (_what, run, s, expected) => {
    expect(stateToRunStep(run, s)).toEqual(expected);
  });
});

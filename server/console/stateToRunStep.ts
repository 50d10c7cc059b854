import type { RunOutcome } from "../../shared/api.js";
import { isRunningPhase } from "../../shared/isRunningPhase.js";
import type { RobotState } from "../../shared/state.js";

/** The run the console is watching for one robot: which START it was (the cleaner's `startedAt`). */
export interface OpenRun {
  id: number;
  runStarted: number;
}

export type RunStep =
  | { type: "none" }
  /** a new run: record it (closing `interrupted` first, if one was still open) */
  | { type: "begin"; interrupted: OpenRun | null }
  /** the open run goes on: remember its progress */
  | { type: "progress"; run: OpenRun }
  /** the open run ended with this outcome */
  | { type: "end"; run: OpenRun; outcome: Exclude<RunOutcome, "running"> };

/**
 * What one state of the stream means for the run history, a pure function of the open run and the state.
 * A run begins when the phase becomes `cleaning` (a START the console had not seen yet: the cleaner's
 * `startedAt` names it) and ends at `done` or `stopped`. A state of another START, or `idle`, while a run is
 * open means the console missed that run's end (say the cleaner restarted): it is closed as `interrupted`.
 */
export function stateToRunStep(open: OpenRun | null, state: RobotState): RunStep {
  const active = isRunningPhase(state.phase);
  const sameRun = open !== null && state.startedAt !== null && open.runStarted === state.startedAt;
  if (active) {
    if (state.startedAt === null) return { type: "none" };
    if (sameRun) return { type: "progress", run: open };
    return { type: "begin", interrupted: open };
  }
  if (open === null) return { type: "none" };
  if (sameRun && (state.phase === "done" || state.phase === "stopped"))
    return { type: "end", run: open, outcome: state.phase };
  // idle, or the end of another START than the open one: the open run's end was never seen
  return { type: "end", run: open, outcome: "interrupted" };
}

import type { RobotState } from "../../shared/state.js";

/**
 * Where a cleaner state puts the run a recorder has open (RunRecorder and PlaybackRecorder follow a run
 * alike): "before" its first cleaning or returning state (not begun: nothing to note), "other" when the
 * state is of another run already (this one was interrupted), "on", or how it ended (idle: interrupted).
 * The first cleaning or returning state gives the run its `startedAt`, the history row's run_started.
 */
export function runStateOf(
  run: { startedAt: number | null },
  s: RobotState,
): "before" | "other" | "on" | "done" | "stopped" | "interrupted" {
  if (run.startedAt === null) {
    if (s.phase !== "cleaning" && s.phase !== "returning") return "before";
    run.startedAt = s.startedAt;
  } else if (s.startedAt !== run.startedAt) return "other";
  if (s.phase === "done" || s.phase === "stopped") return s.phase;
  return s.phase === "idle" ? "interrupted" : "on";
}

import type { Phase } from "./messages.js";

/** A run is on (the robot may be moving): cleaning, or returning to the end-point. */
export function isRunningPhase(phase: Phase): boolean {
  return phase === "cleaning" || phase === "returning";
}

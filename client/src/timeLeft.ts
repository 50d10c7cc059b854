import type { RobotState } from "../../shared/state.js";

/** What the estimate reads of a state. */
export type TimeLeftInput = Pick<
  RobotState,
  "phase" | "progress" | "map" | "moves" | "startedAt" | "ts" | "pose" | "end"
>;

/** Too few tiles cleaned for a pace to mean anything: "estimating…". */
const MIN_CLEANED = 4;

function count(map: readonly string[], code: string): number {
  let n = 0;
  for (const row of map) for (const c of row) if (c === code) n++;
  return n;
}

/**
 * How long the run still takes, ms, from what remains to be cleaned: the tiles known to be reachable and
 * not cleaned yet (progress is cleaned / known, so known = cleaned / progress), each at the pace the run
 * has kept per new tile so far, plus the way from the robot to the end-point at the pace per move. Returning
 * to the end-point: only that way. null while it cannot know (not running, too early to have a pace).
 */
export function estimateTimeLeft(s: TimeLeftInput): number | null {
  if (s.startedAt === null || (s.phase !== "cleaning" && s.phase !== "returning")) return null;
  const elapsed = s.ts - s.startedAt;
  if (elapsed <= 0 || s.moves === 0) return null;
  const msPerMove = elapsed / s.moves;
  const toEnd = Math.abs(s.pose.col - s.end.col) + Math.abs(s.pose.row - s.end.row);
  if (s.phase === "returning") return toEnd * msPerMove;
  const cleaned = count(s.map, "1");
  if (cleaned < MIN_CLEANED || s.progress <= 0) return null;
  const remaining = Math.max(0, cleaned / s.progress - cleaned);
  // the first tile (the start) was cleaned for free: the pace is per tile entered since
  const msPerTile = elapsed / (cleaned - 1);
  return remaining * msPerTile + toEnd * msPerMove;
}

import { TILE_MS, TURN_MS } from "../../shared/robot.js";
import type { RobotState } from "../../shared/state.js";

/** What the estimate reads of a state. */
export type TimeLeftInput = Pick<
  RobotState,
  "phase" | "progress" | "map" | "moves" | "startedAt" | "ts" | "pose" | "end"
>;

/** Too few tiles cleaned for a pace to mean anything: "estimating…". */
const MIN_CLEANED = 4;

/**
 * A move that is not the one onto a new tile may be a translation (TILE_MS) or a turn (TURN_MS); the state
 * does not say which, so it is priced between the two (over the bench's generated rooms the driving time
 * so estimated is within 3-11 % of the true one).
 */
const OTHER_MOVE_MS = (TILE_MS + TURN_MS) / 2;

const BLOCKED = new Set(["x", "t", "p"]);

function count(map: readonly string[], code: string): number {
  let n = 0;
  for (const row of map) for (const c of row) if (c === code) n++;
  return n;
}

/**
 * The objects met so far (4-connected blocked tiles: x, t, p) and, of them, those still suspected (a t or
 * p tile: their rechecks are still to come) rather than settled (all x).
 */
function objectsMet(map: readonly string[]): { settled: number; pending: number } {
  const rows = map.length;
  const cols = map[0]?.length ?? 0;
  const seen = new Uint8Array(rows * cols);
  const blocked = (col: number, row: number): boolean => BLOCKED.has(map[row]?.[col] ?? "");
  let settled = 0;
  let pending = 0;
  for (let row = 0; row < rows; row++)
    for (let col = 0; col < cols; col++) {
      if (seen[row * cols + col] === 1 || !blocked(col, row)) continue;
      seen[row * cols + col] = 1;
      const stack = [col, row];
      let suspect = false;
      while (stack.length > 0) {
        const r = stack.pop() as number;
        const c = stack.pop() as number;
        if (map[r]?.[c] !== "x") suspect = true;
        for (const [nc, nr] of [
          [c + 1, r],
          [c - 1, r],
          [c, r + 1],
          [c, r - 1],
        ] as const) {
          if (nc < 0 || nr < 0 || nc >= cols || nr >= rows) continue;
          if (seen[nr * cols + nc] === 1 || !blocked(nc, nr)) continue;
          seen[nr * cols + nc] = 1;
          stack.push(nc, nr);
        }
      }
      if (suspect) pending++;
      else settled++;
    }
  return { settled, pending };
}

/**
 * How long the run still takes, ms. A run's time is driving plus waiting: the robot stands still while an
 * object it met is re-checked (up to tens of seconds per object; a third of the time of a furnished room).
 * Waits come in lumps, one per object, so a pace over the whole elapsed time mispredicts the rest by as much
 * as the waits so far are more or fewer than those to come; the two are kept apart:
 * - driving so far: one TILE_MS move onto each tile cleaned after the first, OTHER_MOVE_MS for every other
 *   move (never more than the time elapsed); the rest of the elapsed time was waiting;
 * - driving left: the tiles known to be reachable and not cleaned yet (progress is cleaned / known) at the
 *   driving time per new tile so far, plus the way from the robot to the end-point at the driving time
 *   per move; returning to the end-point: only that way;
 * - waiting left: each object still suspected (a t or p tile) as long as each settled object has been
 *   waited for on average (as long as the waiting so far while none is settled). Objects not met yet cannot
 *   be seen from a state and are not counted.
 * null while it cannot know (not running, too early to have a pace).
 */
export function estimateTimeLeft(s: TimeLeftInput): number | null {
  if (s.startedAt === null || (s.phase !== "cleaning" && s.phase !== "returning")) return null;
  const elapsed = s.ts - s.startedAt;
  if (elapsed <= 0 || s.moves === 0) return null;
  const cleaned = count(s.map, "1");
  // the first tile (the start) was cleaned for free: every later one took a move onto it
  const entered = Math.max(0, Math.min(s.moves, cleaned - 1));
  const driven = Math.min(elapsed, entered * TILE_MS + (s.moves - entered) * OTHER_MOVE_MS);
  const toEnd = Math.abs(s.pose.col - s.end.col) + Math.abs(s.pose.row - s.end.row);
  const toEndMs = toEnd * (driven / s.moves);
  if (s.phase === "returning") return toEndMs;
  if (cleaned < MIN_CLEANED || s.progress <= 0) return null;
  const remaining = Math.max(0, cleaned / s.progress - cleaned);
  const { settled, pending } = objectsMet(s.map);
  const waitPerObject = (elapsed - driven) / Math.max(1, settled);
  return remaining * (driven / entered) + toEndMs + pending * waitPerObject;
}

import type { SavedMap } from "../../../shared/savedMap.js";
import type { RobotState } from "../../../shared/state.js";

/**
 * The state to draw: before the first run (idle, no run since boot, nothing known yet) the cleaner's map is
 * empty although the room has a saved map its next START will begin from, so that map is drawn instead.
 * Any other state is drawn as it is: after a run or a carry-back the cleaner's own map is the news.
 */
export function withSavedMap(
  state: RobotState,
  saved: SavedMap | null,
): { state: RobotState; saved: boolean } {
  const blank = state.map.every((row) => /^0*$/.test(row));
  const fits =
    saved !== null &&
    saved.room === state.room &&
    saved.rows === state.map.length &&
    saved.cols === (state.map[0]?.length ?? 0);
  if (!fits || state.phase !== "idle" || state.startedAt !== null || !blank) return { state, saved: false };
  if (!saved.cells.some((row) => row.includes("x"))) return { state, saved: false };
  return { state: { ...state, map: [...saved.cells] }, saved: true };
}

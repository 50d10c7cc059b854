import { defaultSonars, type Scene } from "../../../shared/scene.js";
import type { RobotState } from "../../../shared/state.js";

/**
 * A bare scene (size, start, end, default sonars, no furniture) guessed from the cleaner's state, so the
 * floor and the map can be drawn before the simulator's scene arrives, or when there is no simulator at all
 * (a physical robot). Null when the map is empty.
 */
export function roomFromState(state: RobotState): Scene | null {
  const rows = state.map.length;
  const cols = Math.max(0, ...state.map.map((line) => line.length));
  if (rows < 1 || cols < 1) return null;
  return {
    name: state.room,
    room: { cols, rows, tileSize: 0.3 },
    robot: state.pose,
    start: state.start,
    end: state.end,
    sonars: defaultSonars(cols, rows),
    staticObstacles: [],
    movingObstacles: [],
  };
}

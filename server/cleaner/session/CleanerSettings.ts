import { TILE_MS, TURN_MS } from "../../../shared/robot.js";

/** The cleaner's configuration (config.ts validates it at boot; `createSession` checks it again). */
export interface CleanerSettings {
  /** °C; R-TempOk / R-TempKo */
  maxTemperature: number;
  /** local time of day, "HH:MM"; wraps midnight when from > to, always open when from = to (R-TimeOk) */
  window: { from: string; to: string };
  /** tiles: how close sonar1 must see the robot at START (R-Start) and sonar2 at the end-point (R-End) */
  startDistance: number;
  /** ms: a thermometer or clock reading older than this stops a run and refuses a START */
  sensorTimeoutMs: number;
  strategy: "default" | "seed";
  /** load the saved map at START and save it after a complete run (R-Map) */
  useMap: boolean;
  /** ms of a one-tile forward move */
  tileMs: number;
  /** ms of a 90° turn */
  turnMs: number;
  /** ms: no moveDone or collision within a move's own duration plus this means the robot is lost */
  moveTimeoutMs: number;
  /**
   * default strategy: rechecks of a tile before it is given up (default 3): an object met there off the
   * tile grid is fixed after that many (on the grid after one, or none when met there at two places); a
   * moving object's tile gets twice that many and is never marked x (RecheckPolicy)
   */
  maxRechecks?: number;
  /** default strategy: back-off before a moving object's tile is re-checked, doubled each time (default 1000 ms) */
  recheckBackoffMs?: number;
  /**
   * default strategy: may the robot back onto a tile nobody has seen yet (default true)? The virtual robot
   * reports a collision whichever way it moves; a physical robot with only a front bumper must not
   * (docs/physical-robot.md), so it backs up only over tiles it has already cleaned.
   */
  reverseIntoUnknown?: boolean;
}

export const DEFAULT_CLEANER_SETTINGS: CleanerSettings = {
  maxTemperature: 25,
  window: { from: "06:00", to: "23:00" },
  startDistance: 1,
  sensorTimeoutMs: 5000,
  strategy: "default",
  useMap: true,
  tileMs: TILE_MS,
  turnMs: TURN_MS,
  moveTimeoutMs: 5000,
};

import type { RobotPresence } from "../../../shared/messages.js";
import type { RobotState } from "../../../shared/state.js";

/** Whether a button may be pressed now and, when not, every reason, in words for the person. */
export interface Availability {
  enabled: boolean;
  why: string[];
}

export interface CommandAvailability {
  start: Availability;
  stop: Availability;
  carryBack: Availability;
}

const running = (state: RobotState) => state.phase === "cleaning" || state.phase === "returning";

const can = (why: string[]): Availability => ({ enabled: why.length === 0, why });

/**
 * What START, STOP and "carry back" can do right now, from the robot's state and its components' presence.
 * START follows the cleaner's own list of what would refuse it (the state's `startBlockers`); a cleaner that
 * is offline answers nothing, so nothing can be sent to it. STOP only while a run goes on. Carrying back is
 * the simulated room's (a physical robot is lifted by hand) and only while no run goes on.
 */
export function commandAvailability(state: RobotState | null, presence: RobotPresence): CommandAvailability {
  const cleanerOff = presence.cleaner?.online === false ? ["the cleaner is offline"] : [];
  if (state === null) {
    const none = ["no state from the robot yet", ...cleanerOff];
    return { start: can(none), stop: can(none), carryBack: can(none) };
  }
  // A state without startBlockers (an older cleaner) says nothing either way: the cleaner decides.
  const startWhy = [...cleanerOff, ...(state.startBlockers ?? (running(state) ? ["already cleaning"] : []))];
  const stopWhy = [...cleanerOff, ...(running(state) ? [] : ["nothing to stop: the robot is not cleaning"])];
  const sim = presence.sim;
  const carryWhy = [
    ...cleanerOff,
    ...(running(state) ? ["not while cleaning: STOP first"] : []),
    ...(sim === undefined
      ? ["this robot has no simulated room: carry it to the start point by hand"]
      : sim.online
        ? []
        : ["the simulated room is offline"]),
  ];
  return { start: can(startWhy), stop: can(stopWhy), carryBack: can(carryWhy) };
}

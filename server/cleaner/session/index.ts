/** The cleaner's pure session: the state machine the CleanerService shell runs. */
export type { CleanerSettings } from "./CleanerSettings.js";
export { DEFAULT_CLEANER_SETTINGS } from "./CleanerSettings.js";
export type { Effect } from "./Effect.js";
export type { Session, Transition } from "./Session.js";
export { createSession, isRunning } from "./Session.js";
export type { SessionEvent } from "./SessionEvent.js";
export { step } from "./step.js";
export { toRobotState } from "./toRobotState.js";

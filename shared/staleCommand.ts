/**
 * How long the console waits for the cleaner's answer to a START or STOP before it tells the person it got
 * none (504), ms of wall-clock time. The cleaner must never carry out a command after that: the person was
 * told it did not happen.
 */
export const COMMAND_REPLY_MS = 5000;

/**
 * How far apart the console's and the cleaner's wall clocks may be (separate machines; NTP keeps them within
 * milliseconds). It is taken off the reply window, not added to it: a cleaner whose clock is behind by up to
 * this much still refuses every command the console has stopped waiting for, and on one machine the answer
 * has this long to travel back.
 */
export const COMMAND_CLOCK_TOLERANCE_MS = 1000;

/** The oldest a command may be, by the cleaner's clock, to be carried out. */
export const COMMAND_MAX_AGE_MS = COMMAND_REPLY_MS - COMMAND_CLOCK_TOLERANCE_MS;

/** `4.1 s`: tenths rounded up, so a command just past a limit never reads as at it */
const seconds = (ms: number) => `${Math.ceil(ms / 100) / 10} s`;

/**
 * Why a command stamped `ts` (the console's wall clock, ms since the epoch; `Cmd.ts`) must not be carried out
 * at `now` (the cleaner's wall clock), or null when it may. A command reaches the cleaner late when the
 * broker kept it for a cleaner whose link was down (a persistent session) or a client sent it again after a
 * reconnect: by then the console has answered 504 and the robot would start unasked. One stamped ahead of
 * the cleaner's clock by more than the tolerance says the clocks disagree, and the age check would be void.
 * No stamp (a client older than the field, `npm run simulate`): carried out, as before there was one.
 */
export function staleCommand(ts: number | undefined, now: number): string | null {
  if (ts === undefined) return null;
  const age = now - ts;
  if (age > COMMAND_MAX_AGE_MS)
    return `command is ${seconds(age)} old; commands older than ${seconds(COMMAND_MAX_AGE_MS)} are refused (the console stops waiting for an answer after ${seconds(COMMAND_REPLY_MS)})`;
  if (age < -COMMAND_CLOCK_TOLERANCE_MS)
    return `command is dated ${seconds(-age)} ahead of the cleaner's clock; the console's and the cleaner's clocks must agree within ${seconds(COMMAND_CLOCK_TOLERANCE_MS)} (synchronise them, NTP)`;
  return null;
}

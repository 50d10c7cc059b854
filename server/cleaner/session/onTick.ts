import { driveOn } from "./driveOn.js";
import { sendMove } from "./sendMove.js";
import { isRunning, type Session, type Transition } from "./Session.js";
import { staleReading } from "./staleReading.js";
import { stopRun } from "./stopRun.js";

/**
 * The timer the session asked for is due (nextDeadline): the only place timeouts are noticed (a silent
 * thermometer or clock, a move that never finishes, sonar2 never seeing the robot at the end-point) and
 * where waits end (a blocked backing retried, a recheck back-off over). Each rule holds from its deadline
 * on, exactly, so a tick at the deadline acts.
 */
export function onTick(session: Session, now: number): Transition {
  if (!isRunning(session)) return { session, effects: [] };
  const stale = staleReading(session, now);
  if (stale) return stopRun(session, "sensor-timeout", stale, now);
  const { inFlight, settings, arrivedAt, backing, waitUntil } = session;
  if (inFlight && now >= inFlight.sentAt + inFlight.ms + settings.moveTimeoutMs) {
    const within = ((inFlight.ms + settings.moveTimeoutMs) / 1000).toFixed(1);
    const message = `the robot did not finish move ${inFlight.seq} (${inFlight.move}) within ${within} s`;
    return stopRun(session, "robot-lost", message, now);
  }
  if (arrivedAt !== null && now - arrivedAt >= settings.sensorTimeoutMs)
    return stopRun(session, "robot-lost", "sonar2 does not see the robot at the end-point", now);
  if (backing && backing.retryAt !== null && now >= backing.retryAt && !inFlight)
    return sendMove(
      { ...session, backing: { ...backing, retryAt: null } },
      backing.move,
      backing.remainingMs,
      now,
    );
  if (waitUntil !== null && now >= waitUntil && !inFlight) return driveOn(session, now);
  return { session, effects: [] };
}

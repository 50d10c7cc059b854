import { isRunning, type Session } from "./Session.js";

/**
 * When the session next needs the clock, whatever else happens: the earliest moment `onTick` acts (a
 * thermometer or clock reading turns stale, a move times out, sonar2 has not seen the robot at the
 * end-point in time, a blocked backing is retried, a recheck wait is over). null: it needs no timer (idle,
 * done, stopped).
 */
export function nextDeadline(session: Session): number | null {
  if (!isRunning(session)) return null;
  const { readings, settings, inFlight, arrivedAt, backing, waitUntil } = session;
  const due: number[] = [];
  for (const reading of [readings.temperature, readings.clock])
    if (reading) due.push(reading.at + settings.sensorTimeoutMs);
  if (inFlight) due.push(inFlight.sentAt + inFlight.ms + settings.moveTimeoutMs);
  if (arrivedAt !== null) due.push(arrivedAt + settings.sensorTimeoutMs);
  // waits end only with no move on its way (its answer comes first)
  if (!inFlight && backing?.retryAt != null) due.push(backing.retryAt);
  if (!inFlight && waitUntil !== null) due.push(waitUntil);
  return due.length === 0 ? null : Math.min(...due);
}

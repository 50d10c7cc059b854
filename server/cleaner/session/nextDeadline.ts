import { isRunning, type Session } from "./Session.js";

/**
 * When the session next needs the clock, whatever else happens: the earliest moment `onTick` acts (a
 * thermometer or clock reading turns stale, a move times out, sonar2 has not seen the robot at the
 * end-point in time, a blocked backing is retried, a recheck wait is over). null: it needs no timer (idle,
 * done, stopped).
 *
 * Rounded up to a whole ms, at most 1 ms late and never early (each rule of onTick holds from its deadline
 * on). Moves last whole ms (shared/messages.ts, the 2018 frames) and dead reckoning counts whole ms
 * (Session.partway), so the session acts only at whole ms: then every move starts at one and the robot's
 * answers say whole ms, which the session's arithmetic keeps exactly. A recheck falls due at a fraction of
 * a ms (RecheckPolicy.dueAt spreads rechecks by a power); a move sent right then was cut at 460.998 ms,
 * partway kept 461 and the move resumed for 39 ms, 0.002 ms short: from then on the sim's robot stood
 * 4 micro-tiles off its tiles' centres, touched the wall along the far edge of the 2018 example room
 * (R-AvoidMobile) and bumped its way along the whole last row as if it were blocked.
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
  return due.length === 0 ? null : Math.ceil(Math.min(...due));
}

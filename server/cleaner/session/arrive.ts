import type { Session, Transition } from "./Session.js";

/**
 * The robot stands on the end tile. R-End: the run is done when sonar2's latest reading of this run sees
 * it within startDistance; until then the session waits (a sonar2 reading or the tick's timeout decides).
 */
export function arrive(session: Session, now: number): Transition {
  const { readings, settings, startedAt, map } = session;
  const sonar2 = readings.sonar2;
  const seen =
    sonar2 !== null &&
    sonar2.value !== null &&
    sonar2.value <= settings.startDistance &&
    sonar2.at >= (startedAt ?? -Infinity);
  if (!seen) {
    const first = session.arrivedAt === null;
    return {
      session: { ...session, arrivedAt: session.arrivedAt ?? now, plan: [] },
      effects: first
        ? [{ type: "log", level: "info", message: "at the end-point, waiting for sonar2 to see the robot" }]
        : [],
    };
  }
  const cleaned = map.count("1");
  const message = `the room is clean: ${cleaned} tiles in ${session.moves} moves, ${session.bumps} bumps`;
  return {
    session: { ...session, phase: "done", reason: null, message, endedAt: now, arrivedAt: null, plan: [] },
    effects: [
      { type: "blinker", payload: "off" },
      // R-Map: saved after a complete run, unless maps are off (useMap: neither loaded nor saved)
      ...(session.settings.useMap ? [{ type: "saveMap" as const, rows: map.toSavedRows() }] : []),
      { type: "log", level: "info", message, data: { cleaned, moves: session.moves, bumps: session.bumps } },
    ],
  };
}

import type { Session } from "./Session.js";

/**
 * "no reading from the thermometer for 7.0 s" when the newest thermometer or clock reading is
 * sensorTimeoutMs old or older, else null. A sensor never heard from is not stale here (START refuses it separately).
 */
export function staleReading(session: Session, now: number): string | null {
  const { temperature, clock } = session.readings;
  const limit = session.settings.sensorTimeoutMs;
  for (const [name, r] of [
    ["thermometer", temperature],
    ["clock", clock],
  ] as const) {
    if (r && now - r.at >= limit)
      return `no reading from the ${name} for ${((now - r.at) / 1000).toFixed(1)} s`;
  }
  return null;
}

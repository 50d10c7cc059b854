const DAY_MS = 24 * 3600 * 1000;

/** "HH:MM" or "HH:MM:SS" → ms since midnight; throws on anything else. */
export function parseTimeOfDay(text: string): number {
  const m = /^([01]\d|2[0-3]):([0-5]\d)(?::([0-5]\d))?$/.exec(text);
  if (!m) throw new RangeError(`"${text}" is not a time of day HH:MM[:SS]`);
  return ((Number(m[1]) * 60 + Number(m[2])) * 60 + Number(m[3] ?? 0)) * 1000;
}

/** ms since midnight (any value; wraps around days) → "HH:MM:SS" */
export function formatTimeOfDay(ms: number): string {
  const t = Math.floor((((ms % DAY_MS) + DAY_MS) % DAY_MS) / 1000);
  const pad = (n: number) => String(n).padStart(2, "0");
  return `${pad(Math.floor(t / 3600))}:${pad(Math.floor(t / 60) % 60)}:${pad(t % 60)}`;
}

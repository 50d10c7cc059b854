const TIME_RE = /^([01]\d|2[0-3]):([0-5]\d)(?::([0-5]\d))?$/;

/** "HH:MM" or "HH:MM:SS" → seconds since midnight; throws on anything else. */
export function secondsOfDay(time: string): number {
  const m = TIME_RE.exec(time);
  if (!m) throw new RangeError(`"${time}" is not a time of day (HH:MM or HH:MM:SS)`);
  return Number(m[1]) * 3600 + Number(m[2]) * 60 + Number(m[3] ?? 0);
}

/**
 * Is the clock reading `time` inside the window? From is included, to is not (06:00–23:00 ends at
 * 23:00:00). A window with from > to wraps midnight (22:00–06:00); from = to is open all day.
 */
export function insideWindow(time: string, window: { from: string; to: string }): boolean {
  const t = secondsOfDay(time);
  const from = secondsOfDay(window.from);
  const to = secondsOfDay(window.to);
  if (from === to) return true;
  return from < to ? t >= from && t < to : t >= from || t < to;
}

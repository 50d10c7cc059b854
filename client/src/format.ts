/** Words and numbers as the console shows them. */

/** 65_000 → "1 min 05 s", 3_725_000 → "1 h 02 min", 4_200 → "4 s" */
export function formatDuration(ms: number): string {
  const s = Math.max(0, Math.round(ms / 1000));
  if (s < 60) return `${s} s`;
  const m = Math.floor(s / 60);
  if (m < 60) return `${m} min ${String(s % 60).padStart(2, "0")} s`;
  return `${Math.floor(m / 60)} h ${String(m % 60).padStart(2, "0")} min`;
}

/** A wall-clock time (epoch ms) as local "2026-12-12 13:05" */
export function formatDateTime(ms: number): string {
  const d = new Date(ms);
  return `${d.getFullYear()}-${two(d.getMonth() + 1)}-${two(d.getDate())} ${two(d.getHours())}:${two(d.getMinutes())}`;
}

/**
 * A time on the robot's clock: epoch ms as local HH:MM:SS (always 24 h, whatever the browser's locale), a
 * virtual clock's ms since boot as +m:ss
 */
export function formatClockTime(ms: number): string {
  if (ms > 1e12) {
    const d = new Date(ms);
    return `${two(d.getHours())}:${two(d.getMinutes())}:${two(d.getSeconds())}`;
  }
  const s = Math.floor(ms / 1000);
  return `+${Math.floor(s / 60)}:${String(s % 60).padStart(2, "0")}`;
}

function two(n: number): string {
  return String(n).padStart(2, "0");
}

export function percent(share: number): string {
  return `${Math.round(share * 100)} %`;
}

/** How long the run has gone on (to now while it runs, else to its end); null before any run. */
export function elapsedMs(
  phase: string,
  startedAt: number | null,
  endedAt: number | null,
  now: number,
): number | null {
  if (startedAt === null) return null;
  const active = phase === "cleaning" || phase === "returning";
  const end = active ? now : (endedAt ?? now);
  return Math.max(0, end - startedAt);
}

/** Play time as the player shows it: 65_300 → "1:05.3", 3_725_000 → "1:02:05.0". */
export function formatPlayTime(ms: number): string {
  const tenths = Math.max(0, Math.floor(ms / 100));
  const s = Math.floor(tenths / 10);
  const two = (n: number) => String(n).padStart(2, "0");
  const rest = `${two(s % 60)}.${tenths % 10}`;
  const m = Math.floor(s / 60);
  return m < 60 ? `${m}:${rest}` : `${Math.floor(m / 60)}:${two(m % 60)}:${rest}`;
}

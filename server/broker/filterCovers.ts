/**
 * Whether every topic `requested` can match is also matched by `allowed` (MQTT topic filters, 3.1.1 §4.7):
 * the test for a subscription against an account's read rights. A literal level is covered by the same
 * literal or `+`; `+` only by `+`; `#` only by `#`. `$`-topics (the broker's, §4.7.2) are never covered by a
 * wildcard at the first level, so no account reads `$SYS/#` unless it is named.
 */
export function filterCovers(allowed: string, requested: string): boolean {
  const a = allowed.split("/");
  const r = requested.split("/");
  if (r[0]?.startsWith("$") && a[0] !== r[0]) return false;
  for (let i = 0; i < r.length; i++) {
    const want = r[i];
    const have = a[i];
    if (have === "#") return true;
    if (have === undefined || want === "#") return false;
    if (want === "+" ? have !== "+" : have !== "+" && have !== want) return false;
  }
  return a.length === r.length;
}

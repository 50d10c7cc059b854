/**
 * The generated rooms a bench's `--from N --to N` picks (bench:moves, bench:timeleft): seeds from `from` to
 * `to`, at most 10,000 of them. Throws, naming the flag, on anything else.
 */
/** parseArgs options of `--from` and `--to` (default: rooms 1 to 100, the bench's). */
export const ROOM_RANGE_OPTIONS = {
  from: { type: "string", default: "1" },
  to: { type: "string", default: "100" },
} as const;

export function roomRange(fromArg: string, toArg: string): { from: number; to: number } {
  const from = Number(fromArg);
  const to = Number(toArg);
  if (!Number.isInteger(from) || from < 1)
    throw new RangeError(`--from must be an integer >= 1, got ${fromArg}`);
  if (!Number.isInteger(to) || to < from || to - from >= 10_000)
    throw new RangeError(`--to must be an integer from --from (${from}) to ${from + 9_999}, got ${toArg}`);
  return { from, to };
}

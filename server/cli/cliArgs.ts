/** A wrong argument: the CLI prints the message and its usage, and exits 2. */
export class UsageError extends Error {}

export type CliArgs<T> = { ok: true; args: T } | { ok: false; exit: 0 | 2 };

/**
 * The start of every CLI's `main`: `parse` reads the arguments, or answers "help" (the usage goes to stdout,
 * exit 0), or throws a UsageError (its message and the usage go to stderr, exit 2). node:util parseArgs'
 * own errors (an unknown flag, a missing value) are usage errors too; any other error is the CLI's own.
 */
export function cliArgs<T>(name: string, usage: string, parse: () => T | "help"): CliArgs<T> {
  let args: T | "help";
  try {
    args = parse();
  } catch (err) {
    if (!(err instanceof UsageError) && !isParseArgsError(err)) throw err;
    process.stderr.write(`${name}: ${(err as Error).message}\n${usage}`);
    return { ok: false, exit: 2 };
  }
  if (args === "help") {
    process.stdout.write(usage);
    return { ok: false, exit: 0 };
  }
  return { ok: true, args };
}

/** node:util parseArgs throws a TypeError with an ERR_PARSE_ARGS_* code. */
function isParseArgsError(err: unknown): boolean {
  const code = (err as { code?: unknown } | null)?.code;
  return typeof code === "string" && code.startsWith("ERR_PARSE_ARGS_");
}

/**
 * The end of every CLI: what `main` resolves to is the exit code; what it throws is the CLI's own failure
 * (usage errors were answered by `cliArgs`), printed after the CLI's name and exit 1: its message, or its
 * stack for the tools whose failures are more likely bugs than bad input (`detail: "stack"`).
 */
export function runCli(
  name: string,
  main: () => Promise<number>,
  detail: "message" | "stack" = "message",
): void {
  main().then(
    (code) => {
      process.exitCode = code;
    },
    (err: unknown) => {
      const text = detail === "stack" ? ((err as Error).stack ?? String(err)) : (err as Error).message;
      process.stderr.write(`${name}: ${text}\n`);
      process.exitCode = 1;
    },
  );
}

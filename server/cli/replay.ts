/**
 * `npm run replay -- FILE [--verify] [--json]`: re-simulate a run file (docs/replay.md) and compare what
 * happened with what the recording says happened. Without --json a few lines for a person; with --json one
 * object `{"ok","divergence","got"}`. Exit codes: 0 the replay gives the recording's run, 1 it diverges,
 * 2 a bad argument or a file that is no valid run file (the field and why on stderr). --verify only prints
 * the verdict, not the replay's figures.
 */
import { readFile } from "node:fs/promises";
import { parseArgs } from "node:util";
import { parseRunFile, RunFileError } from "../replay/parseRunFile.js";
import { replayRun, ReplayError, type ReplayReport } from "../../sim/RunReplayer.js";
import { cliArgs, runCli, UsageError } from "./cliArgs.js";

const USAGE = `usage: npm run replay -- FILE [--verify] [--json]

  FILE       a run file ({"format":"ddr-run",…}: npm run simulate -- --record, or a History export)
  --verify   print only the verdict (same, or the first divergence)
  --json     print one JSON object {"ok","divergence","got"}
`;

function parse(argv: string[]): { file: string; verify: boolean; json: boolean } | "help" {
  const parsed = parseArgs({
    args: argv,
    options: {
      verify: { type: "boolean" },
      json: { type: "boolean" },
      help: { type: "boolean", short: "h" },
    },
    strict: true,
    allowPositionals: true,
  });
  if (parsed.values.help) return "help";
  const [file, ...rest] = parsed.positionals;
  if (file === undefined) throw new UsageError("FILE is required");
  if (rest.length > 0) throw new UsageError(`one FILE only (also got ${JSON.stringify(rest[0])})`);
  return { file, verify: parsed.values.verify ?? false, json: parsed.values.json ?? false };
}

function summary(report: ReplayReport, verify: boolean): string {
  const d = report.divergence;
  const verdict = d
    ? `diverges at sim time ${d.simTimeMs} ms\n  expected ${JSON.stringify(d.expected)}\n  got      ${JSON.stringify(d.got)}`
    : "replays exactly: same events, bumps, visited tiles and final pose";
  if (verify) return `${verdict}\n`;
  const g = report.got;
  const p = g.finalPose;
  return [
    verdict,
    `  ${g.events} sim events, ${g.bumps} bumps, final pose (${p.x}, ${p.y}) facing ${p.facing}`,
    `  visited:`,
    ...g.visitedGrid.map((row) => `    ${row}`),
    "",
  ].join("\n");
}

async function main(): Promise<number> {
  const cli = cliArgs("replay", USAGE, () => parse(process.argv.slice(2)));
  if (!cli.ok) return cli.exit;
  const args = cli.args;
  let report: ReplayReport;
  try {
    const text = await readFile(args.file, "utf8").catch((err: NodeJS.ErrnoException) => {
      throw new RunFileError(`cannot be read (${err.code ?? err.message})`);
    });
    report = replayRun(parseRunFile(text));
  } catch (err) {
    if (!(err instanceof RunFileError) && !(err instanceof ReplayError)) throw err;
    process.stderr.write(`replay: ${args.file}: ${err.message}\n`);
    return 2;
  }
  process.stdout.write(args.json ? `${JSON.stringify(report)}\n` : summary(report, args.verify));
  return report.ok ? 0 : 1;
}

runCli("replay", main, "stack");

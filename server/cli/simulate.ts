/**
 * `npm run simulate -- --scene FILE [--strategy default|seed] [--map FILE|--no-map] [--start-distance N] [--json]`: one whole
 * cleaning run of the real system (broker, devices, sim, robot adapter, cleaner, blinker) in this process on
 * a virtual clock, as fast as the machine allows (server/tools/runSimulation.ts). With --json, exactly one
 * JSON object on stdout (issue 4's shape); else a short summary. Bad arguments: a message naming the flag
 * on stderr, exit code 2.
 */
import path from "node:path";
import { parseArgs } from "node:util";
import type { RunFile } from "../../shared/runFile.js";
import { writeFileAtomic } from "../atomicWrite.js";
import {
  runSimulation,
  SimulationInputError,
  type SimulationOptions,
  type SimulationResult,
} from "../tools/runSimulation.js";
import { cliArgs, runCli, UsageError } from "./cliArgs.js";

const USAGE = `usage: npm run simulate -- --scene FILE [--strategy default|seed] [--map FILE | --no-map] [--json]
                             [--start-distance N] [--max-sim-ms N]

  --scene FILE     the room: a scene file (sim/scenes/*.json) or a 2018 sceneConfig.js
  --strategy S     the cleaner's goal strategy: default (ours) or seed (the 2018 rule); default: default
  --map FILE       start from this saved map (maps/{room}.json format); default: a fresh empty MAPS_DIR
  --no-map         no map at all: none loaded, none saved (USE_MAP=false)
  --start-distance N
                   sonar1 must see the robot within N tiles for START (START_DISTANCE; default 1): the
                   2018 scenes of sim/scenes/legacy/ start the robot 2 to 4.3 tiles down sonar1's beam
  --json           print one JSON object instead of the summary
  --max-sim-ms N   give up after N ms of sim time from START (default: 5 s per tile, 30 min to 12 h)
  --record FILE    write the run file (docs/replay.md; npm run replay -- FILE re-simulates it)
`;

/** The flags as SimulationOptions plus the output format; a UsageError names the flag that is wrong. */
function parseSimulateArgs(
  argv: string[],
): { options: SimulationOptions; json: boolean; record: string | null } | "help" {
  const { values } = parseArgs({
    args: argv,
    options: {
      scene: { type: "string" },
      strategy: { type: "string" },
      map: { type: "string" },
      "no-map": { type: "boolean" },
      json: { type: "boolean" },
      "max-sim-ms": { type: "string" },
      record: { type: "string" },
      "start-distance": { type: "string" },
      help: { type: "boolean", short: "h" },
    },
    strict: true,
    allowPositionals: false,
  });
  if (values.help) return "help";
  if (!values.scene) throw new UsageError("--scene FILE is required");
  const strategy = values.strategy ?? "default";
  if (strategy !== "default" && strategy !== "seed")
    throw new UsageError(`--strategy must be default or seed (got ${JSON.stringify(strategy)})`);
  if (values.map !== undefined && values["no-map"])
    throw new UsageError("--map and --no-map cannot be used together");
  const options: SimulationOptions = {
    scene: values.scene,
    strategy,
    map: values["no-map"]
      ? { kind: "none" }
      : values.map !== undefined
        ? { kind: "file", file: values.map }
        : { kind: "fresh" },
  };
  const cap = values["max-sim-ms"];
  if (cap !== undefined) {
    const ms = Number(cap);
    if (!/^\d+$/.test(cap) || !(ms > 0))
      throw new UsageError(`--max-sim-ms must be a whole number of ms > 0 (got ${JSON.stringify(cap)})`);
    options.maxSimMs = ms;
  }
  const distance = values["start-distance"];
  if (distance !== undefined) {
    const tiles = Number(distance);
    // the same bounds as the console's settings (shared/settings.ts), so a run here is one a user can set up
    if (distance.trim() === "" || !Number.isFinite(tiles) || !(tiles > 0) || tiles > 10)
      throw new UsageError(
        `--start-distance must be a number of tiles > 0 and <= 10 (got ${JSON.stringify(distance)})`,
      );
    options.config = { startDistance: tiles };
  }
  if (values.record === "") throw new UsageError("--record needs a FILE");
  return { options, json: values.json ?? false, record: values.record ?? null };
}

const seconds = (ms: number) => `${(ms / 1000).toFixed(1)} s`;

/** A few lines for a person. */
function summary(r: SimulationResult): string {
  const m = r.moves;
  const how = r.outcome === "done" ? "done" : `${r.outcome} (${r.reason ?? "no reason"})`;
  const p = r.planner;
  return [
    `${r.scene} (${r.strategy} strategy): ${how}`,
    `  ${m.total} moves (${m.forward} forward, ${m.backward} backward, ${m.turnLeft + m.turnRight} turns), ${r.bumps} bumps`,
    `  cleaned ${r.cells.cleaned} of ${r.cells.reachable} reachable tiles; map ${r.mapSaved ? "saved" : "not saved"}`,
    `  sim time ${seconds(r.simTimeMs)}, wall time ${seconds(r.wallTimeMs)}`,
    `  planner: ${p.calls} calls, mean ${p.meanMs} ms, p99 ${p.p99Ms} ms, max ${p.maxMs} ms`,
    `  visited (ground truth):`,
    ...r.visitedGrid.map((row) => `    ${row}`),
    "",
  ].join("\n");
}

async function main(): Promise<number> {
  const cli = cliArgs("simulate", USAGE, () => parseSimulateArgs(process.argv.slice(2)));
  if (!cli.ok) return cli.exit;
  const parsed = cli.args;
  let result: SimulationResult;
  let recording: RunFile | null = null;
  const record = parsed.record;
  if (record !== null) {
    parsed.options.onRecording = (file) => (recording = file);
    // the entry point, like the composition root, is where the real time of day may enter
    parsed.options.wallNow = () => Date.now();
  }
  try {
    result = await runSimulation(parsed.options);
  } catch (err) {
    if (!(err instanceof SimulationInputError)) throw err;
    process.stderr.write(`simulate: ${err.flag}: ${err.message}\n`);
    return 2;
  }
  if (record !== null) {
    const file: RunFile | null = recording;
    if (file === null) process.stderr.write(`simulate: --record: START was refused, no run to record\n`);
    else await writeFileAtomic(path.resolve(record), `${JSON.stringify(file)}\n`);
  }
  process.stdout.write(parsed.json ? `${JSON.stringify(result)}\n` : summary(result));
  return result.outcome === "unfinished" ? 1 : 0;
}

runCli("simulate", main, "stack");

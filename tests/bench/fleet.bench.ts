/**
 * The fleet benchmark of issue 7: many robots cleaning at once in one deployment, on the real clock at
 * SIM_SPEED 1 (not a timed test: it prints figures for the README and writes tests/bench/results/fleet.json).
 *
 *   npm run bench:fleet -- [robots, default 50] [seconds measured, default 90] [scene]
 *
 * One process runs everything (broker, console, devices, and per robot a sim, a cleaner, a blinker and an
 * adapter, each on its own MQTT connection), as `ROBOTS=ddr,ddr-02,… npm start` would. Every robot is
 * started through the REST API as a console user; after a warm-up the window measures:
 *   - CPU: process.cpuUsage() over the window (all threads), per robot per second;
 *   - broker messages: publishes the embedded broker received, and deliveries it made, per second
 *     (System.inFlight counts both for every connection of the process);
 *   - state latency: from the cleaner stamping a state (`ts`, clock time at SIM_SPEED 1 = wall time) to a
 *     subscriber of `ddr/+/state` on the same broker receiving it, as the console does;
 *   - event-loop delay (perf_hooks), the reason latency grows when the one process is busy.
 * The default room (20×20, furnished) takes longer to clean than warm-up and window together, so every
 * robot cleans throughout; the figures say how many still were at the end.
 */
import { mkdtemp, mkdir, rm, writeFile } from "node:fs/promises";
import os from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { parseArgs } from "node:util";
import { monitorEventLoopDelay, performance } from "node:perf_hooks";
import prettier from "prettier";
import type { RobotState } from "../../shared/state.js";
import { topicFilter } from "../../shared/topicTable.js";
import { startSystem, type System } from "../../server/system.js";
import { ApiClient } from "../helpers/ApiClient.js";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../..");
const PASSWORD = "bench-password-1";
const WARMUP_MS = 10_000;
/** the event-loop monitor's timer period; its samples include it, so it is subtracted */
const LOOP_RESOLUTION_MS = 10;
const sleep = (ms: number) => new Promise((r) => setTimeout(r, ms));

function quantile(sorted: readonly number[], q: number): number {
  if (sorted.length === 0) return Number.NaN;
  return sorted[Math.min(sorted.length - 1, Math.ceil(q * sorted.length) - 1)] as number;
}

const round = (v: number, digits = 1) => Math.round(v * 10 ** digits) / 10 ** digits;
/** ns of a monitorEventLoopDelay sample → ms the loop was late */
const lag = (ns: number) => round(Math.max(0, ns / 1e6 - LOOP_RESOLUTION_MS));

/** ddr, ddr-02, …, ddr-50: the first is the deployment's default robot (ROBOT_ID). */
function fleetIds(count: number): string[] {
  return Array.from({ length: count }, (_, i) => (i === 0 ? "ddr" : `ddr-${String(i + 1).padStart(2, "0")}`));
}

/** `[robots] [seconds] [scene]`, read by node:util's parseArgs (strict: an unknown option is an error). */
function benchArgs(argv: string[]): { robots: number; seconds: number; scene: string } {
  const { positionals } = parseArgs({ args: argv, allowPositionals: true, strict: true, options: {} });
  if (positionals.length > 3)
    throw new Error(`at most 3 arguments (robots seconds scene), got ${positionals.length}`);
  const [robotsArg = "50", secondsArg = "90", scene = "tests/bench/scenes/furnished-20x20.json"] =
    positionals;
  const robots = Number(robotsArg);
  const seconds = Number(secondsArg);
  if (!Number.isInteger(robots) || robots < 1 || robots > 200)
    throw new Error(`robots must be a whole number 1-200, got ${robotsArg}`);
  if (!(seconds >= 5 && seconds <= 3600)) throw new Error(`seconds must be 5-3600, got ${secondsArg}`);
  return { robots, seconds, scene };
}

const ready = (s: RobotState | undefined) =>
  !!s &&
  s.robotConnected &&
  s.conditions.sonar1 !== null &&
  s.conditions.temperature !== null &&
  s.conditions.clock !== null;

async function waitUntil(check: () => boolean, what: string, ms: number): Promise<void> {
  const until = performance.now() + ms;
  while (!check()) {
    if (performance.now() > until) throw new Error(`${what}: not within ${ms / 1000} s`);
    await sleep(50);
  }
}

async function bench(robotCount: number, seconds: number, scene: string): Promise<void> {
  const root = await mkdtemp(path.join(os.tmpdir(), "ddr-bench-fleet-"));
  const robots = fleetIds(robotCount);
  const bootStart = performance.now();
  let system: System | null = null;
  try {
    system = await startSystem({
      host: "127.0.0.1",
      port: 0,
      mqttPort: 0,
      simPort: 0,
      hueMockPort: 0,
      dataDir: path.join(root, "data"),
      mapsDir: path.join(root, "maps"),
      adminPassword: PASSWORD,
      simSpeed: 1,
      clockStart: "10:00",
      logLevel: "silent",
      robots,
      scenes: [scene],
    });
    const bootMs = performance.now() - bootStart;
    const sys = system;
    const states = new Map<string, RobotState>();
    let measuring = false;
    const latencies: number[] = [];
    const watcher = await sys.connectBus("bench-watch");
    await watcher.subscribe(topicFilter("state"), (s) => {
      const receivedAt = Date.now();
      states.set(s.robot, s);
      if (measuring) latencies.push(receivedAt - s.ts);
    });
    await waitUntil(
      () => robots.every((r) => ready(states.get(r))),
      "every robot connected and seen",
      120_000,
    );
    const api = new ApiClient(sys.url);
    if ((await api.login("admin", PASSWORD)).status !== 200) throw new Error("login failed");
    const startsAt = performance.now();
    for (const robot of robots) {
      const res = await api.json<{ accepted: boolean; reason?: string }>(
        "POST",
        `/api/robots/${robot}/start`,
      );
      if (res.status !== 202) throw new Error(`START ${robot}: ${res.status} ${res.body.reason ?? ""}`);
    }
    const startAllMs = performance.now() - startsAt;
    await sleep(WARMUP_MS);
    const cleaning = () =>
      robots.filter((r) => ["cleaning", "returning"].includes(states.get(r)?.phase ?? "")).length;
    const cleaningAtStart = cleaning();
    const moves = () => robots.reduce((sum, r) => sum + (states.get(r)?.moves ?? 0), 0);
    const moves0 = moves();

    const loop = monitorEventLoopDelay({ resolution: LOOP_RESOLUTION_MS });
    const { inFlight } = sys;
    const t0 = performance.now();
    const cpu0 = process.cpuUsage();
    const routed0 = inFlight.routed;
    const delivered0 = inFlight.delivered;
    const frames0 = inFlight.simIn + inFlight.simOut;
    loop.enable();
    measuring = true;
    await sleep(seconds * 1000);
    measuring = false;
    loop.disable();
    const cpu = process.cpuUsage(cpu0);
    const elapsedS = (performance.now() - t0) / 1000;
    const cpuMs = (cpu.user + cpu.system) / 1000;
    const sorted = [...latencies].sort((a, b) => a - b);
    const result = {
      robots: robotCount,
      scene,
      simSpeed: 1,
      windowS: round(elapsedS),
      bootS: round(bootMs / 1000),
      startAllS: round(startAllMs / 1000, 2),
      cleaning: { atWindowStart: cleaningAtStart, atWindowEnd: cleaning() },
      cpu: {
        processPercentOfOneCore: round((cpuMs / (elapsedS * 1000)) * 100),
        perRobotMsPerS: round(cpuMs / elapsedS / robotCount, 2),
        perRobotPercentOfOneCore: round((cpuMs / elapsedS / robotCount / 1000) * 100, 2),
      },
      broker: {
        publishesInPerS: Math.round((inFlight.routed - routed0) / elapsedS),
        deliveriesOutPerS: Math.round((inFlight.delivered - delivered0) / elapsedS),
        /** deliveries per publish: how many subscribers an average message has */
        fanOut: round((inFlight.delivered - delivered0) / Math.max(1, inFlight.routed - routed0)),
      },
      simFramesPerS: Math.round((inFlight.simIn + inFlight.simOut - frames0) / elapsedS),
      movesPerS: round((moves() - moves0) / elapsedS),
      stateLatencyMs: {
        samples: sorted.length,
        p50: quantile(sorted, 0.5),
        p95: quantile(sorted, 0.95),
        p99: quantile(sorted, 0.99),
        max: sorted.at(-1) ?? Number.NaN,
      },
      eventLoopDelayMs: {
        p50: lag(loop.percentile(50)),
        p99: lag(loop.percentile(99)),
        max: lag(loop.max),
      },
      rssMiB: Math.round(process.memoryUsage().rss / 2 ** 20),
    };
    const machine = {
      cpu: os.cpus()[0]?.model ?? "unknown",
      cores: os.cpus().length,
      memoryGiB: Math.round(os.totalmem() / 2 ** 30),
      node: process.version,
      platform: `${os.platform()} ${os.release()}`,
      loadAverage: os.loadavg().map((l) => round(l, 2)),
    };
    const rows: Array<[string, string]> = [
      [
        "robots cleaning (window start → end)",
        `${cleaningAtStart} → ${result.cleaning.atWindowEnd} of ${robotCount}`,
      ],
      ["window", `${result.windowS} s at SIM_SPEED 1, after ${WARMUP_MS / 1000} s of warm-up`],
      ["process CPU", `${result.cpu.processPercentOfOneCore} % of one core`],
      [
        "CPU per robot",
        `${result.cpu.perRobotMsPerS} ms/s (${result.cpu.perRobotPercentOfOneCore} % of a core)`,
      ],
      ["broker publishes in", `${result.broker.publishesInPerS} /s`],
      [
        "broker deliveries out",
        `${result.broker.deliveriesOutPerS} /s (${result.broker.fanOut} per publish)`,
      ],
      ["robot moves", `${result.movesPerS} /s`],
      ["sim TCP frames", `${result.simFramesPerS} /s`],
      [
        "state latency",
        `p50 ${result.stateLatencyMs.p50} / p95 ${result.stateLatencyMs.p95} / p99 ${result.stateLatencyMs.p99} / max ${result.stateLatencyMs.max} ms (${sorted.length} states)`,
      ],
      [
        "event-loop delay",
        `p50 ${result.eventLoopDelayMs.p50} / p99 ${result.eventLoopDelayMs.p99} / max ${result.eventLoopDelayMs.max} ms`,
      ],
      ["RSS", `${result.rssMiB} MiB`],
      ["boot / START all", `${result.bootS} s / ${result.startAllS} s`],
    ];
    process.stdout.write(
      `fleet.bench: ${robotCount} robots in one deployment, ${scene}\n` +
        `machine: ${machine.cpu}, ${machine.cores} cores, node ${machine.node}, load ${machine.loadAverage.join(" ")}\n\n` +
        rows.map(([k, v]) => `  ${k.padEnd(38)} ${v}`).join("\n") +
        "\n",
    );
    const dir = path.join(ROOT, "tests/bench/results");
    await mkdir(dir, { recursive: true });
    const file = path.join(dir, "fleet.json");
    const json = { date: new Date().toISOString(), machine, result };
    // formatted as the repository formats JSON, so `prettier --check .` stays clean while the file is there
    const options = (await prettier.resolveConfig(file)) ?? {};
    await writeFile(file, await prettier.format(JSON.stringify(json), { ...options, parser: "json" }));
    process.stdout.write(`\nwritten ${path.relative(ROOT, file)}\n`);
  } finally {
    await system?.stop();
    await rm(root, { recursive: true, force: true });
  }
}

let args: ReturnType<typeof benchArgs>;
try {
  args = benchArgs(process.argv.slice(2));
} catch (err) {
  process.stderr.write(
    `bench:fleet: ${(err as Error).message}\nusage: npm run bench:fleet -- [robots] [seconds] [scene]\n`,
  );
  process.exit(2);
}
bench(args.robots, args.seconds, args.scene).catch((err: unknown) => {
  process.stderr.write(`fleet.bench failed: ${(err as Error).stack ?? String(err)}\n`);
  process.exitCode = 1;
});

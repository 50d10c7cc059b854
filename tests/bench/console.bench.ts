/**
 * Console benchmarks on the real clock at SIM_SPEED 1 (not timed tests: they print figures for the README).
 *
 *   npm run bench:console -- stop [tries, default 50]
 *     From STOP pressed (the POST leaves the client) to the robot halted in the simulated room, over `tries`
 *     fresh systems, each STOP pressed at a random moment of a run, every fifth during a turn (a halt stops
 *     a turn at once; the 2018 robot finished it first). Target: p99 ≤ 100 ms.
 *   npm run bench:console -- dashboards [clients, default 200] [seconds, default 30]
 *     That many dashboard clients, each its own logged-in session with MQTT over WebSocket subscribed as the
 *     page does, while the robot cleans: how long each state update takes from the cleaner to every client.
 *     Target: p99 ≤ 250 ms.
 *
 * Everything runs in this process (the clients in a worker thread, so their work is measured as theirs),
 * against 127.0.0.1 only.
 */
import { mkdtemp, rm } from "node:fs/promises";
import os from "node:os";
import path from "node:path";
import { performance } from "node:perf_hooks";
import { Worker } from "node:worker_threads";
import { startSystem, type System } from "../../server/system.js";
import type { Config } from "../../server/config.js";
import { ApiClient } from "../helpers/ApiClient.js";
import { eventually } from "../helpers/eventually.js";
import { seededRandom } from "../helpers/seededRandom.js";

const PASSWORD = "bench-password-1";

function quantile(sorted: readonly number[], q: number): number {
  if (sorted.length === 0) return Number.NaN;
  return sorted[Math.min(sorted.length - 1, Math.ceil(q * sorted.length) - 1)] as number;
}

function summary(values: readonly number[]): string {
  const s = [...values].sort((a, b) => a - b);
  const f = (v: number) => v.toFixed(1);
  return `n=${s.length} p50=${f(quantile(s, 0.5))} p95=${f(quantile(s, 0.95))} p99=${f(quantile(s, 0.99))} max=${f(s[s.length - 1] ?? NaN)} ms`;
}

const sleep = (ms: number) => new Promise((r) => setTimeout(r, ms));

async function boot(dataDir: string, mapsDir: string, extra: Partial<Config> = {}): Promise<System> {
  return startSystem({
    host: "127.0.0.1",
    port: 0,
    mqttPort: 0,
    simPort: 0,
    hueMockPort: 0,
    dataDir,
    mapsDir,
    adminPassword: PASSWORD,
    simSpeed: 1,
    clockStart: "10:00",
    logLevel: "silent",
    ...extra,
  });
}

/** Straight motion (forward or back): the heading is a whole quarter; during a turn it is not. */
function turning(system: System): boolean {
  const heading = system.sim?.world.pose().heading ?? 0;
  return Math.abs(heading / 90 - Math.round(heading / 90)) > 1e-6;
}

async function benchStop(tries: number): Promise<void> {
  const root = await mkdtemp(path.join(os.tmpdir(), "ddr-bench-stop-"));
  const straight: number[] = [];
  const duringTurn: number[] = [];
  const random = seededRandom(2018);
  try {
    for (let i = 0; i < tries; i++) {
      // A fresh room each time: START needs the robot on its start-point. Users and secrets are kept.
      const system = await boot(path.join(root, "data"), path.join(root, `maps-${i}`));
      try {
        const sim = system.sim;
        if (!sim) throw new Error("no sim");
        const api = new ApiClient(system.url);
        if ((await api.login("admin", PASSWORD)).status !== 200) throw new Error("login failed");
        await sleep(300); // the sonars report, the cleaner knows where the robot is
        const start = await api.json<{ accepted: boolean; reason?: string }>("POST", "/api/robots/ddr/start");
        if (start.status !== 202) throw new Error(`START refused: ${start.body.reason ?? start.status}`);
        await sleep(600 + random() * 3000);
        // Every fifth STOP is pressed during a turn, so that case is measured too (a turn is not halted).
        if (i % 5 === 4) await eventually(() => turning(system), "a turn", 20_000);
        else await eventually(() => sim.world.isMoving(), "the robot moving", 5000);
        const turn = turning(system);
        // Halted: at rest from that moment on. A move that ends by itself just after the press, followed
        // by the next one, is not a halt: a snapshot showing motion again starts the search over.
        let halted = 0;
        const seen = () => {
          if (sim.world.isMoving()) halted = 0;
          else if (halted === 0) halted = performance.now();
        };
        const offEvent = sim.onEvent(seen);
        const offSnapshot = sim.onSnapshot(seen);
        const t0 = performance.now();
        const stop = await api.request("POST", "/api/robots/ddr/stop");
        if (stop.status !== 202) throw new Error("STOP refused");
        await eventually(() => halted > 0, "the robot halted", 5000);
        await sleep(400); // still at rest well after the STOP was answered
        offEvent();
        offSnapshot();
        if (halted === 0 || sim.world.isMoving()) throw new Error("the robot moved again after STOP");
        (turn ? duringTurn : straight).push(halted - t0);
      } finally {
        await system.stop();
      }
    }
  } finally {
    await rm(root, { recursive: true, force: true });
  }
  const all = [...straight, ...duringTurn];
  process.stdout.write(
    `console.bench stop: STOP pressed → robot halted in the sim, SIM_SPEED 1, ${tries} tries\n` +
      `  all presses:            ${summary(all)}\n` +
      `  during straight motion: ${summary(straight)}\n` +
      `  during a turn: ${duringTurn.length ? summary(duringTurn) : "none"}\n`,
  );
}

/** The worker: `clients` MQTT-over-WebSocket dashboards, each with its session cookie, as the page subscribes. */
const CLIENTS_SOURCE = `
const { parentPort, workerData } = require("node:worker_threads");
const mqtt = require(workerData.mqttPath);
const { wsUrl, origin, cookies } = workerData;
const latencies = [];
let messages = 0;
let connected = 0;
let measuring = false;
const clients = cookies.map((cookie, i) => {
  const c = mqtt.connect(wsUrl, {
    protocolVersion: 4, clientId: "bench-web-" + i, reconnectPeriod: 0, keepalive: 30,
    wsOptions: { headers: { cookie, origin } },
  });
  c.on("connect", () => {
    c.subscribe(["ddr/ddr/state", "ddr/ddr/log", "ddr/ddr/scene", "ddr/ddr/sim", "ddr/devices/hueLamp/status"], { qos: 0 });
    if (++connected === cookies.length) parentPort.postMessage({ type: "connected" });
  });
  c.on("error", (err) => parentPort.postMessage({ type: "error", error: String(err) }));
  c.on("message", (topic, payload, packet) => {
    messages++;
    if (!measuring || topic !== "ddr/ddr/state" || packet.retain) return;
    const state = JSON.parse(payload.toString());
    latencies.push(Date.now() - state.ts);
  });
  return c;
});
parentPort.on("message", (m) => {
  if (m === "measure") { measuring = true; messages = 0; }
  if (m === "report") {
    measuring = false;
    parentPort.postMessage({ type: "report", latencies, messages, open: clients.filter((c) => c.connected).length });
    for (const c of clients) c.end(true);
  }
});
`;

async function benchDashboards(count: number, seconds: number): Promise<void> {
  const root = await mkdtemp(path.join(os.tmpdir(), "ddr-bench-dash-"));
  const system = await boot(path.join(root, "data"), path.join(root, "maps"), { sessionIdleMinutes: 60 });
  try {
    const origin = system.url;
    const cookies: string[] = [];
    const t0 = performance.now();
    // One session per client, as 200 browsers would have; logged in a few at a time (scrypt is slow).
    for (let i = 0; i < count; i += 4) {
      const batch = Array.from({ length: Math.min(4, count - i) }, async () => {
        const api = new ApiClient(system.url);
        if ((await api.login("admin", PASSWORD)).status !== 200) throw new Error("login failed");
        return api.cookieHeader();
      });
      cookies.push(...(await Promise.all(batch)));
    }
    const loginMs = performance.now() - t0;
    const worker = new Worker(CLIENTS_SOURCE, {
      eval: true,
      workerData: {
        wsUrl: `${system.url.replace("http", "ws")}/mqtt`,
        origin,
        cookies,
        mqttPath: path.join(process.cwd(), "node_modules/mqtt/build/index.js"),
      },
    });
    const next = (type: string) =>
      new Promise<Record<string, unknown>>((resolve, reject) => {
        const on = (m: Record<string, unknown>) => {
          if (m.type === "error") return reject(new Error(String(m.error)));
          if (m.type !== type) return;
          worker.off("message", on);
          resolve(m);
        };
        worker.on("message", on);
      });
    await next("connected");
    const api = new ApiClient(system.url);
    await api.login("admin", PASSWORD);
    await sleep(500);
    const start = await api.json<{ reason?: string }>("POST", "/api/robots/ddr/start");
    if (start.status !== 202) throw new Error(`START refused: ${start.body.reason ?? start.status}`);
    worker.postMessage("measure");
    const cpu0 = process.cpuUsage();
    await sleep(seconds * 1000);
    const cpu = process.cpuUsage(cpu0);
    const report = next("report");
    worker.postMessage("report");
    const r = (await report) as { latencies: number[]; messages: number; open: number };
    await api.request("POST", "/api/robots/ddr/stop");
    await worker.terminate();
    const states = r.latencies.length / count;
    process.stdout.write(
      `console.bench dashboards: ${count} clients (sessions logged in in ${(loginMs / 1000).toFixed(1)} s), ` +
        `${seconds} s of cleaning at SIM_SPEED 1, ${r.open} still connected\n` +
        `  state delivery, cleaner → each client: ${summary(r.latencies)}\n` +
        `  ${states.toFixed(0)} states per client, ${Math.round(r.messages / seconds)} MQTT messages/s to the clients ` +
        `(state, sim, log, lamp); process CPU ${(((cpu.user + cpu.system) / 1e6 / seconds) * 100).toFixed(0)} % of one core\n`,
    );
  } finally {
    await system.stop();
    await rm(root, { recursive: true, force: true });
  }
}

const [what = "all", a, b] = process.argv.slice(2);
if (what === "stop" || what === "all") await benchStop(Number(a ?? 50));
if (what === "dashboards" || what === "all")
  await benchDashboards(Number((what === "all" ? undefined : a) ?? 200), Number(b ?? 30));
process.exit(0);

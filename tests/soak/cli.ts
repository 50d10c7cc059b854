/**
 * npm run soak [-- minutes]: the soak of issue 7 at full length (default 60 minutes of simulated time, the
 * equivalent of 72 s at SIM_SPEED 50, on the virtual clock as fast as the machine goes). Prints the figures,
 * writes them to tests/soak/results/soak.json, and exits 1 when something grew.
 */
import { mkdir, writeFile } from "node:fs/promises";
import path from "node:path";
import { fileURLToPath } from "node:url";
import prettier from "prettier";
import { mb } from "./probe.js";
import { runSoak } from "./soak.js";

const HERE = path.dirname(fileURLToPath(import.meta.url));
const minutes = Number(process.argv[2] ?? 60);
if (!(minutes >= 3)) {
  process.stderr.write(`soak: minutes must be a number >= 3, got ${process.argv[2]}\n`);
  process.exit(2);
}
const out = (line: string) => process.stdout.write(`${line}\n`);
const report = await runSoak({ simMs: minutes * 60_000, warmupMs: 2 * 60_000, onProgress: out });
const { warm, end, counts } = report;
const row = (what: string, a: string | number, b: string | number) =>
  out(`  ${what.padEnd(28)} ${String(a).padStart(12)} ${String(b).padStart(12)}`);
out(`soak: ${(report.simMs / 60_000).toFixed(1)} min of sim time in ${(report.wallMs / 1000).toFixed(1)} s`);
out(
  `  ${counts.starts} STARTs (${counts.refused} refused), ${counts.stops} STOPs, ended by themselves ` +
    `${JSON.stringify(counts.ended)}, ${counts.moves} moves, collisions ${JSON.stringify(counts.collisions)}`,
);
out(`  ${counts.mqttPublishes} MQTT publishes, ${counts.simFrames} sim frames`);
row("", `after warm-up`, `at the end`);
row("heap after GC (MB)", mb(warm.heapUsed), mb(end.heapUsed));
row("MQTT connections", warm.buses, end.buses);
row("virtual-clock timers", warm.clockTimers, end.clockTimers);
for (const k of new Set([...Object.keys(warm.resources), ...Object.keys(end.resources)]))
  row(`resource ${k}`, warm.resources[k] ?? 0, end.resources[k] ?? 0);
for (const k of new Set([...Object.keys(warm.listeners), ...Object.keys(end.listeners)]))
  row(`listeners on ${k}`, warm.listeners[k] ?? 0, end.listeners[k] ?? 0);
await mkdir(path.join(HERE, "results"), { recursive: true });
const file = path.join(HERE, "results", "soak.json");
// formatted as the repository formats JSON, so `prettier --check .` stays clean while the file is there
const options = (await prettier.resolveConfig(file)) ?? {};
await writeFile(file, await prettier.format(JSON.stringify(report), { ...options, parser: "json" }));
if (report.problems.length > 0) {
  out(`FAILED:\n  ${report.problems.join("\n  ")}`);
  process.exit(1);
}
out("stable: heap within 10 %, the same resources, listeners and timers");

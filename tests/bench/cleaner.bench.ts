/**
 * `npm run bench`: the cleaner against its targets (issue 4). Every scene of sim/scenes/ and
 * tests/bench/scenes/ runs with both strategies through the whole system (`runSimulation`, as
 * `npm run simulate` does); the planner-*.json scenes (200×200) run only in the planner micro-benchmark
 * (plannerMicro.ts: the pure session against the pure World), which also times the 50×50 room. Prints a
 * table and the targets met or missed, and writes tests/bench/results/cleaner.json (not committed: the
 * README's Performance section holds the figures).
 *
 *   npm run bench [-- --only SUBSTRING]
 */
import { mkdir, readdir, writeFile } from "node:fs/promises";
import os from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { parseArgs } from "node:util";
import * as prettier from "prettier";
import type { Scene } from "../../shared/scene.js";
import { loadSceneFile } from "../../sim/sceneLoader.js";
import { runSimulation, type SimulationResult } from "../../server/tools/runSimulation.js";
import { runPlannerMicro, type MicroResult } from "./plannerMicro.js";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../..");
const SCENE_DIRS = ["sim/scenes", "tests/bench/scenes"];
const STRATEGIES = ["default", "seed"] as const;
type Strategy = (typeof STRATEGIES)[number];

/** The 2018 system on the public scenes (issue 4), replayed with one 200 ms command per move. */
const FIGURES_2018: Record<string, { moves?: number; bumps?: number; cleaned?: number; reachable?: number }> =
  {
    "tests/bench/scenes/public/empty-8x8.json": { moves: 86 },
    "tests/bench/scenes/public/seed-empty-8x8.json": { moves: 88 },
    "tests/bench/scenes/public/fixed-8x8.json": { moves: 197, bumps: 16 },
    "tests/bench/scenes/public/unreachable-end-6x6.json": { moves: 79 },
    "tests/bench/scenes/public/mobile-8x8.json": { cleaned: 61, reachable: 62 },
  };

type Kind = "empty" | "furnished" | "mobile";

/** START_DISTANCE for the 2018 scenes (sim/scenes/legacy/): their player starts 2 to 4.3 tiles from sonar1. */
const LEGACY_START_DISTANCE = 5;

interface Row {
  file: string;
  scene: string;
  kind: Kind;
  size: string;
  strategy: Strategy;
  result: Omit<SimulationResult, "visitedGrid" | "map">;
}

interface Target {
  what: string;
  met: boolean;
  detail: string;
}

async function sceneFiles(): Promise<string[]> {
  const out: string[] = [];
  const walk = async (dir: string): Promise<void> => {
    for (const entry of await readdir(path.join(ROOT, dir), { withFileTypes: true })) {
      const rel = path.posix.join(dir, entry.name);
      if (entry.isDirectory()) await walk(rel);
      else if (/\.(json|js)$/.test(entry.name)) out.push(rel);
    }
  };
  for (const dir of SCENE_DIRS) await walk(dir);
  return out.sort();
}

function kindOf(scene: Scene): Kind {
  if (scene.movingObstacles.length > 0) return "mobile";
  return scene.staticObstacles.length > 0 ? "furnished" : "empty";
}

const pct = (a: number, b: number) => (b === 0 ? "-" : `${((100 * a) / b).toFixed(1)}%`);
const fixed = (v: number, d = 2) => v.toFixed(d);

function table(rows: Row[]): string {
  const head = [
    "scene",
    "strategy",
    "outcome",
    "cleaned",
    "moves",
    "moves/tile",
    "turns",
    "bumps",
    "sim s",
    "wall s",
    "p99 ms",
    "def/seed",
  ];
  const seedMoves = new Map(
    rows.filter((r) => r.strategy === "seed").map((r) => [r.file, r.result.moves.total]),
  );
  const lines = rows.map((r) => {
    const x = r.result;
    const seed = seedMoves.get(r.file) ?? 0;
    const ratio = r.strategy === "default" && seed > 0 ? x.moves.total / seed : null;
    return [
      r.file.replace(/^tests\/bench\/scenes\//, "bench/").replace(/^sim\/scenes\//, "sim/"),
      r.strategy,
      x.outcome === "done" ? "done" : x.outcome === "stopped" ? `stopped:${x.reason ?? ""}` : x.outcome,
      `${x.cells.cleaned}/${x.cells.reachable}`,
      String(x.moves.total),
      fixed(x.moves.total / Math.max(1, x.cells.reachable)),
      String(x.moves.turnLeft + x.moves.turnRight),
      String(x.bumps),
      fixed(x.simTimeMs / 1000, 1),
      fixed(x.wallTimeMs / 1000, 2),
      fixed(x.planner.p99Ms, 3),
      ratio === null ? "" : fixed(ratio),
    ];
  });
  const all = [head, ...lines];
  const widths = head.map((_, i) => Math.max(...all.map((l) => (l[i] ?? "").length)));
  return all.map((l) => l.map((c, i) => c.padEnd(widths[i] ?? 0)).join("  ")).join("\n");
}

function targets(
  rows: Row[],
  micro: Array<{ file: string; strategy: Strategy; result: MicroResult }>,
): Target[] {
  const out: Target[] = [];
  const get = (file: string, s: Strategy) => rows.find((r) => r.file === file && r.strategy === s);
  const files = [...new Set(rows.map((r) => r.file))];
  for (const file of files) {
    const d = get(file, "default");
    const s = get(file, "seed");
    if (!d || !s || d.result.outcome === "refused" || s.result.outcome === "refused") continue;
    const { cleaned, reachable } = d.result.cells;
    out.push({
      what: `${file}: default cleans every reachable tile`,
      met: cleaned === reachable,
      detail: `${cleaned} of ${reachable} (${pct(cleaned, reachable)}); seed ${s.result.cells.cleaned}`,
    });
    const ratio = d.result.moves.total / s.result.moves.total;
    if (d.kind === "empty")
      out.push({
        what: `${file}: default never more moves than seed (empty room)`,
        met: d.result.moves.total <= s.result.moves.total,
        detail: `${d.result.moves.total} vs ${s.result.moves.total} (×${fixed(ratio)})`,
      });
    else
      out.push({
        what: `${file}: default ≤ 0.6× seed's moves (${d.kind})`,
        met: ratio <= 0.6,
        detail: `${d.result.moves.total} vs ${s.result.moves.total} (×${fixed(ratio)}; limit ${Math.floor(0.6 * s.result.moves.total)})`,
      });
    const old = FIGURES_2018[file];
    if (d.kind !== "empty" && old?.moves !== undefined)
      out.push({
        what: `${file}: default ≤ 0.6× the 2018 moves`,
        met: d.result.moves.total <= 0.6 * old.moves,
        detail: `${d.result.moves.total} vs 2018's ${old.moves} (×${fixed(d.result.moves.total / old.moves)}; limit ${Math.floor(0.6 * old.moves)})`,
      });
    if (old) {
      const within = (ours: number, theirs: number) => Math.abs(ours - theirs) <= 0.1 * theirs;
      const parts: string[] = [];
      let met = true;
      if (old.moves !== undefined) {
        met &&= within(s.result.moves.total, old.moves);
        parts.push(
          `moves ${s.result.moves.total} vs ${old.moves} (${pct(s.result.moves.total - old.moves, old.moves)})`,
        );
      }
      if (old.bumps !== undefined) {
        met &&= within(s.result.bumps, old.bumps);
        parts.push(`bumps ${s.result.bumps} vs ${old.bumps}`);
      }
      if (old.cleaned !== undefined) {
        met &&= within(s.result.cells.cleaned, old.cleaned);
        parts.push(
          `cleaned ${s.result.cells.cleaned}/${s.result.cells.reachable} vs ${old.cleaned}/${old.reachable}`,
        );
      }
      out.push({ what: `${file}: seed within 10% of 2018`, met, detail: parts.join(", ") });
    }
  }
  const fifty = rows.find((r) => r.size === "50x50" && r.strategy === "default");
  if (fifty)
    out.push({
      what: `planner p99 ≤ 2 ms per call on 50×50 (whole system, default)`,
      met: fifty.result.planner.p99Ms <= 2,
      detail: `p99 ${fifty.result.planner.p99Ms} ms over ${fifty.result.planner.calls} calls, max ${fifty.result.planner.maxMs} ms`,
    });
  for (const m of micro.filter((x) => x.strategy === "default")) {
    const limit = m.file.includes("200x200") ? 20 : 2;
    out.push({
      what: `planner p99 ≤ ${limit} ms per call (micro-benchmark, ${m.file}, default)`,
      met: m.result.planner.p99Ms <= limit,
      detail: `p99 ${m.result.planner.p99Ms} ms over ${m.result.planner.calls} calls, max ${m.result.planner.maxMs} ms`,
    });
  }
  const twenty = rows.filter((r) => r.size === "20x20" && r.kind === "furnished");
  for (const r of twenty)
    out.push({
      what: `${r.file} (${r.strategy}) simulates to the end in ≤ 5 s wall`,
      met: r.result.wallTimeMs <= 5000 && ["done", "stopped"].includes(r.result.outcome),
      detail: `${fixed(r.result.wallTimeMs / 1000)} s (${r.result.outcome})`,
    });
  return out;
}

async function main(): Promise<void> {
  const { values } = parseArgs({ options: { only: { type: "string" } }, strict: true });
  const machine = {
    cpu: os.cpus()[0]?.model ?? "unknown",
    cores: os.cpus().length,
    memoryGiB: Math.round(os.totalmem() / 2 ** 30),
    node: process.version,
    platform: `${os.platform()} ${os.release()}`,
    loadAverage: os.loadavg().map((l) => Math.round(l * 100) / 100),
  };
  process.stdout.write(
    `machine: ${machine.cpu}, ${machine.cores} cores, node ${machine.node}, load ${machine.loadAverage.join(" ")}\n`,
  );
  const rows: Row[] = [];
  const micro: Array<{ file: string; strategy: Strategy; result: MicroResult }> = [];
  for (const file of await sceneFiles()) {
    if (values.only && !file.includes(values.only)) continue;
    const scene = await loadSceneFile(path.join(ROOT, file));
    const size = `${scene.room.cols}x${scene.room.rows}`;
    const microOnly = path.basename(file).startsWith("planner-");
    for (const strategy of STRATEGIES) {
      if (microOnly || size === "50x50") {
        const result = runPlannerMicro(scene, strategy);
        micro.push({ file, strategy, result });
        process.stdout.write(
          `micro ${file} ${strategy}: ${result.outcome}, ${result.cells.cleaned}/${result.cells.reachable} cleaned, ${result.moves} moves, ${result.bumps} bumps, planner p99 ${result.planner.p99Ms} ms (${result.planner.calls} calls), ${fixed(result.wallTimeMs / 1000)} s\n`,
        );
      }
      if (microOnly) continue;
      const {
        visitedGrid: _v,
        map: _m,
        ...result
      } = await runSimulation({
        scene: path.join(ROOT, file),
        strategy,
        // a 2018 scene starts the robot where its player stood, which sonar1 sees a few tiles away
        ...(file.endsWith(".js") ? { config: { startDistance: LEGACY_START_DISTANCE } } : {}),
      });
      rows.push({ file, scene: scene.name, kind: kindOf(scene), size, strategy, result });
      process.stdout.write(
        `${file} ${strategy}: ${result.outcome}, ${result.moves.total} moves, ${result.cells.cleaned}/${result.cells.reachable}, ${fixed(result.wallTimeMs / 1000)} s\n`,
      );
    }
  }
  process.stdout.write(`\n${table(rows)}\n\n`);
  const checked = targets(rows, micro);
  for (const t of checked) process.stdout.write(`${t.met ? "met   " : "MISSED"}  ${t.what}: ${t.detail}\n`);
  const missed = checked.filter((t) => !t.met).length;
  process.stdout.write(`\n${checked.length - missed} targets met, ${missed} missed\n`);
  const dir = path.join(ROOT, "tests/bench/results");
  await mkdir(dir, { recursive: true });
  const file = path.join(dir, "cleaner.json");
  const json = { date: new Date().toISOString(), machine, rows, micro, targets: checked };
  // formatted as the repository formats JSON, so `prettier --check .` stays clean while the file is there
  const options = (await prettier.resolveConfig(file)) ?? {};
  await writeFile(file, await prettier.format(JSON.stringify(json), { ...options, parser: "json" }));
  process.stdout.write(`written ${path.relative(ROOT, file)}\n`);
}

main().catch((err: unknown) => {
  process.stderr.write(`bench: ${(err as Error).stack ?? String(err)}\n`);
  process.exitCode = 1;
});

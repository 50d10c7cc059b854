/**
 * `npm run bench`: the cleaner against its targets (issue 4). Every scene of sim/scenes/ and
 * tests/bench/scenes/ runs with both strategies through the whole system (`runSimulation`, as
 * `npm run simulate` does); the planner-*.json scenes (200×200) run only in the planner micro-benchmark
 * (plannerMicro.ts: the pure session against the pure World), which also times the 50×50 room. Prints a
 * table and the targets met or missed, and writes tests/bench/results/cleaner.json (not committed: the
 * README's Performance section holds the figures).
 * Issue 13 adds the distance to the floor: per scene the lower bound (planner/lowerBound.ts), a run with
 * the room's true map given (`--map` built from the scene's own obstacles), the first run, seed, all as
 * ratios to the bound; 100 generated furnished rooms and 100 with a ball (pure session + World, as the
 * micro-benchmark runs them, the whole system would take an hour); the process exits 1 when a target is
 * missed. "floor" is the first-run floor (planner/firstRunFloor.ts), proved for every run sure to clean the
 * room, names read or not; the target lines also give the name-blind floor (nameBlindFloor), which holds
 * only for runs that ignore object names.
 *
 *   npm run bench [-- --only SUBSTRING] [--generated N] [--workers N]
 * --only runs the scenes whose path holds SUBSTRING (and no generated rooms unless --generated says how
 * many); --generated N runs N of each kind of generated room (default 100); --workers N spreads them over N
 * processes (default: the cores, at most 4).
 */
import { mkdir, mkdtemp, readdir, rm, writeFile } from "node:fs/promises";
import os from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { parseArgs } from "node:util";
import * as prettier from "prettier";
import type { Scene } from "../../shared/scene.js";
import {
  firstRunFloor,
  nameBlindFloor,
  type FirstRunFloor,
} from "../../server/cleaner/planner/firstRunFloor.js";
import { loadSceneFile } from "../../sim/sceneLoader.js";
import { runSimulation } from "../../server/tools/runSimulation.js";
import { runGenerated, tourTimingsApart } from "./benchChildren.js";
import { STRATEGIES, WALL_RUNS, fixed, isWallTimed, kindOf, type Row, type Strategy } from "./benchRow.js";
import { table } from "./cleanerTable.js";
import { targets } from "./cleanerTargets.js";
import { floorRoom } from "./floorRoom.js";
import { floorTargets } from "./floorTargets.js";
import { runPlannerMicro, type MicroResult } from "./plannerMicro.js";
import { staticRechecks, truthRows } from "./runGeneratedRoom.js";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../..");
const SCENE_DIRS = ["sim/scenes", "tests/bench/scenes"];
const GENERATED = 100;

/** START_DISTANCE for the 2018 scenes (sim/scenes/legacy/): their player starts 2 to 4.3 tiles from sonar1. */
const LEGACY_START_DISTANCE = 5;

/** The floor (and in it the bound) of the room the scene really is: its tiles, pose, end-point, objects. */
function floorOf(scene: Scene): FirstRunFloor {
  return firstRunFloor(floorRoom(scene));
}

/** The scene's true map as a saved map (x on every tile a robot cannot clean), for `--map`. */
function truthMap(scene: Scene): { room: string; cols: number; rows: number; cells: string[] } {
  return { room: scene.name, cols: scene.room.cols, rows: scene.room.rows, cells: truthRows(scene) };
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

async function main(): Promise<void> {
  const { values } = parseArgs({
    options: {
      only: { type: "string" },
      generated: { type: "string" },
      workers: { type: "string" },
    },
    strict: true,
  });
  const count = values.generated === undefined ? (values.only ? 0 : GENERATED) : Number(values.generated);
  const workers = values.workers === undefined ? Math.min(4, os.cpus().length) : Number(values.workers);
  if (!Number.isInteger(count) || count < 0 || count > 1000)
    throw new RangeError(
      `--generated must be a whole number of rooms from 0 to 1000, got ${values.generated}`,
    );
  if (!Number.isInteger(workers) || workers < 1 || workers > 64)
    throw new RangeError(`--workers must be a whole number from 1 to 64, got ${values.workers}`);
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
  const scenes = new Map<string, Scene>();
  const rechecks = new Map<string, number>();
  const mapsDir = await mkdtemp(path.join(os.tmpdir(), "ddr-bench-maps-"));
  for (const file of await sceneFiles()) {
    if (values.only && !file.includes(values.only)) continue;
    const scene = await loadSceneFile(path.join(ROOT, file));
    scenes.set(file, scene);
    const size = `${scene.room.cols}x${scene.room.rows}`;
    const microOnly = path.basename(file).startsWith("planner-");
    const floor = microOnly ? null : floorOf(scene);
    const blindFloor = microOnly ? null : nameBlindFloor(floorRoom(scene)).moves;
    const bound = floor?.bound ?? null;
    const mapFile = path.join(mapsDir, `${scene.name}.json`);
    if (!microOnly) await writeFile(mapFile, JSON.stringify(truthMap(scene)));
    // bumps per static object need the tile of each bump: a pure first run (micro) tells them
    if (!microOnly && kindOf(scene) !== "mobile") {
      const settings = file.endsWith(".js") ? { startDistance: LEGACY_START_DISTANCE } : {};
      const r = runPlannerMicro(scene, "default", Infinity, null, settings);
      rechecks.set(file, staticRechecks(scene, r.rechecksByObject));
    }
    for (const strategy of [...STRATEGIES, "map" as const]) {
      if ((microOnly || size === "50x50") && strategy !== "map") {
        const result = runPlannerMicro(scene, strategy);
        micro.push({ file, strategy, result });
        process.stdout.write(
          `micro ${file} ${strategy}: ${result.outcome}, ${result.cells.cleaned}/${result.cells.reachable} cleaned, ${result.moves} moves, ${result.bumps} bumps, planner p99 ${result.planner.p99Ms} ms (${result.planner.calls} calls), ${fixed(result.wallTimeMs / 1000)} s\n`,
        );
      }
      if (microOnly || bound === null) continue;
      const {
        visitedGrid: _v,
        map: _m,
        ...result
      } = await runSimulation({
        scene: path.join(ROOT, file),
        strategy: strategy === "map" ? "default" : strategy,
        ...(strategy === "map" ? { map: { kind: "file" as const, file: mapFile } } : {}),
        // a 2018 scene starts the robot where its player stood, which sonar1 sees a few tiles away
        ...(file.endsWith(".js") ? { config: { startDistance: LEGACY_START_DISTANCE } } : {}),
      });
      const kind = kindOf(scene);
      // the floor's proof needs furniture that stays: no moving objects, no timed ones
      const lasting = kind !== "mobile" && scene.staticObstacles.every((o) => !o.activeMs);
      rows.push({
        file,
        scene: scene.name,
        kind,
        size,
        strategy,
        result,
        bound,
        floor: lasting ? floor : null,
        blindFloor: lasting ? blindFloor : null,
      });
      process.stdout.write(
        `${file} ${strategy}: ${result.outcome}, ${result.moves.total} moves, ${result.cells.cleaned}/${result.cells.reachable}, bound ${bound.moves}, ${fixed(result.wallTimeMs / 1000)} s\n`,
      );
    }
  }
  for (const r of rows.filter(isWallTimed)) {
    r.wallRunsMs = [r.result.wallTimeMs];
    for (let k = 1; k < WALL_RUNS; k++) {
      const again = await runSimulation({ scene: path.join(ROOT, r.file), strategy: "default" });
      if (again.moves.total !== r.result.moves.total)
        throw new Error(
          `${r.file}: a repeated run took ${again.moves.total} moves, the first ${r.result.moves.total}`,
        );
      r.wallRunsMs.push(again.wallTimeMs);
    }
    process.stdout.write(
      `${r.file} default again: ${r.wallRunsMs.map((ms) => fixed(ms / 1000)).join(", ")} s\n`,
    );
  }
  await rm(mapsDir, { recursive: true, force: true });
  // The generated rooms after the scenes, not beside them: their workers keep both cores busy, and the scenes'
  // wall and planner timings (the 20×20 run, the plan and repair p99s) are figures of a machine doing that work
  // alone, as a user's `npm run simulate` is. Their move counts do not depend on it either way.
  const generated = await runGenerated(count, workers);
  process.stdout.write(`\n${table(rows)}\n\n`);
  const fifty = [...scenes.entries()].find(([, sc]) => sc.room.cols === 50 && sc.room.rows === 50)?.[0];
  const tour = fifty ? await tourTimingsApart(path.join(ROOT, fifty)) : null;
  const checked = [...targets(rows, micro), ...floorTargets(rows, generated, scenes, tour, rechecks)];
  for (const t of checked) process.stdout.write(`${t.met ? "met   " : "MISSED"}  ${t.what}: ${t.detail}\n`);
  const missed = checked.filter((t) => !t.met).length;
  process.stdout.write(`\n${checked.length - missed} targets met, ${missed} missed\n`);
  const dir = path.join(ROOT, "tests/bench/results");
  await mkdir(dir, { recursive: true });
  const file = path.join(dir, "cleaner.json");
  const json = { date: new Date().toISOString(), machine, rows, micro, generated, tour, targets: checked };
  // formatted as the repository formats JSON, so `prettier --check .` stays clean while the file is there
  const options = (await prettier.resolveConfig(file)) ?? {};
  await writeFile(file, await prettier.format(JSON.stringify(json), { ...options, parser: "json" }));
  process.stdout.write(`written ${path.relative(ROOT, file)}\n`);
  // a missed target fails the command, so a regression cannot pass unnoticed
  if (missed > 0) process.exitCode = 1;
}

main().catch((err: unknown) => {
  process.stderr.write(`bench: ${(err as Error).stack ?? String(err)}\n`);
  process.exitCode = 1;
});

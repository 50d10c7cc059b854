/**
 * `npm run bench:optimum`: the exact optimum of every small scene from a real MILP solver
 * (tests/tools/coverageOptimum.ts, HiGHS in WebAssembly), beside the lower bound the cleaner bench judges
 * by, and, when `npm run bench` has written tests/bench/results/cleaner.json, the moves of the default
 * strategy with the true map and on a first run, as ratios to the optimum. It says for each scene whether
 * the bench's "≤ 1.25× the bound with the map" can be met at all (the optimum is ≤ 1.25× the bound), and
 * exits 1 if the bound is ever above the optimum (the bound would be wrong) or a solve does not finish.
 *
 *   npm run bench:optimum [-- --only SUBSTRING] [--max-tiles N] [--seconds N]
 *
 * --max-tiles (default 64: the 8×8 rooms) skips larger scenes; --seconds caps the solver per scene
 * (default 900).
 */
import { readFile, readdir } from "node:fs/promises";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { parseArgs } from "node:util";
import { lowerBound } from "../../server/cleaner/planner/lowerBound.js";
import { reachableTiles } from "../../server/tools/groundTruth.js";
import { loadSceneFile } from "../../sim/sceneLoader.js";
import { coverageOptimum } from "../tools/coverageOptimum.js";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../..");

/** What `npm run bench` wrote: the moves of each scene per strategy. */
interface BenchRow {
  file: string;
  strategy: string;
  result: { moves: { total: number } };
}

async function benchMoves(): Promise<Map<string, number>> {
  try {
    const json = JSON.parse(await readFile(path.join(ROOT, "tests/bench/results/cleaner.json"), "utf8")) as {
      rows: BenchRow[];
    };
    return new Map(json.rows.map((r) => [`${r.file} ${r.strategy}`, r.result.moves.total]));
  } catch {
    return new Map();
  }
}

async function main(): Promise<void> {
  const { values } = parseArgs({
    options: { only: { type: "string" }, "max-tiles": { type: "string" }, seconds: { type: "string" } },
  });
  const maxTiles = Number(values["max-tiles"] ?? 64);
  const seconds = Number(values.seconds ?? 900);
  if (!Number.isInteger(maxTiles) || maxTiles < 1) throw new RangeError("--max-tiles: a whole number ≥ 1");
  if (!(seconds > 0)) throw new RangeError("--seconds: a number > 0");
  const files: string[] = [];
  for (const dir of ["sim/scenes", "tests/bench/scenes"])
    for (const name of await readdir(path.join(ROOT, dir), { recursive: true }))
      if (/\.(json|js)$/.test(name) && (values.only === undefined || `${dir}/${name}`.includes(values.only)))
        files.push(`${dir}/${name}`);
  const moves = await benchMoves();
  const fixed = (n: number): string => `×${n.toFixed(2)}`;
  let failed = 0;
  process.stdout.write(
    "scene | tiles | bound | optimum | LP | optimum ÷ bound | 1.25× bound reachable | with map ÷ optimum | first run ÷ optimum | s\n",
  );
  for (const file of files.sort()) {
    const scene = await loadSceneFile(path.join(ROOT, file));
    const room = { tiles: reachableTiles(scene).rows, start: scene.robot, end: scene.end };
    const tiles = room.tiles.join("").split("1").length - 1;
    if (tiles > maxTiles) continue;
    const bound = lowerBound(room).moves;
    const began = performance.now();
    const opt = await coverageOptimum(room, { seconds });
    const took = (performance.now() - began) / 1000;
    const withMap = moves.get(`${file} map`);
    const firstRun = moves.get(`${file} default`);
    if (bound > opt.moves) failed++;
    if (!opt.exact) failed++;
    process.stdout.write(
      [
        file,
        tiles,
        bound,
        opt.exact ? opt.moves : `≥ ${opt.moves} (not finished)`,
        opt.lpRelaxation.toFixed(2),
        fixed(opt.moves / bound),
        opt.moves <= 1.25 * bound ? "yes" : `no: ${opt.moves} > ${(1.25 * bound).toFixed(2)}`,
        withMap === undefined ? "—" : `${withMap} ${fixed(withMap / opt.moves)}`,
        firstRun === undefined ? "—" : `${firstRun} ${fixed(firstRun / opt.moves)}`,
        took.toFixed(1),
      ].join(" | ") + "\n",
    );
  }
  if (failed > 0) {
    process.stdout.write(`${failed} problems: a bound above the optimum, or a solve that did not finish\n`);
    process.exitCode = 1;
  }
}

main().catch((err: unknown) => {
  process.stderr.write(`${err instanceof Error ? err.message : String(err)}\n`);
  process.exitCode = 2;
});

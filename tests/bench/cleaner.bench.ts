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
import type { Pose } from "../../shared/tiles.js";
import { plan } from "../../server/cleaner/planner/astar.js";
import {
  firstRunFloor,
  nameBlindFloor,
  type FirstRunFloor,
} from "../../server/cleaner/planner/firstRunFloor.js";
import type { LowerBound } from "../../server/cleaner/planner/lowerBound.js";
import { TileMap } from "../../server/cleaner/planner/TileMap.js";
import { fork } from "node:child_process";
import { loadSceneFile } from "../../sim/sceneLoader.js";
import { runSimulation, type SimulationResult } from "../../server/tools/runSimulation.js";
import { floorRoom } from "./floorRoom.js";
import { runPlannerMicro, type MicroResult } from "./plannerMicro.js";
import { runGeneratedRoom, staticRechecks, truthRows, type GeneratedRow } from "./runGeneratedRoom.js";
import type { TourTimings } from "./tourTimings.js";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../..");
const SCENE_DIRS = ["sim/scenes", "tests/bench/scenes"];
const STRATEGIES = ["default", "seed"] as const;
/** "map": the default strategy with the room's true map given, as a second run has it */
type Strategy = (typeof STRATEGIES)[number] | "map";
const GENERATED = 100;
const WORKER = fileURLToPath(new URL("./generatedWorker.ts", import.meta.url));
const TOUR_WORKER = fileURLToPath(new URL("./tourWorker.ts", import.meta.url));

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
  bound: LowerBound;
  /** the first-run floor; null with moving or timed objects (its proof is for furniture that stays) */
  floor: FirstRunFloor | null;
  /** the floor of runs that ignore object names (nameBlindFloor), beside it: what names can save */
  blindFloor: number | null;
  /** the wall-clock ms of each run of it, where the bench repeats a timed run (WALL_RUNS): the first is `result`'s */
  wallRunsMs?: number[];
}

/**
 * Runs of the furnished 20×20 first run the ≤ 1 s wall line is judged by (their median). One run's wall time
 * on this 2-core machine swings by a third between runs of the same code (0.64–1.15 s on Dec 18), as the
 * plan's line below has its median of 5; the runs' moves are checked to be the same (the run is deterministic).
 */
const WALL_RUNS = 3;

/** The row the ≤ 1 s wall line is about: the furnished 20×20 room's first run. */
const isWallTimed = (r: Row): boolean =>
  r.size === "20x20" && r.kind === "furnished" && r.strategy === "default";

/** The floor (and in it the bound) of the room the scene really is: its tiles, pose, end-point, objects. */
function floorOf(scene: Scene): FirstRunFloor {
  return firstRunFloor(floorRoom(scene));
}

/** The scene's true map as a saved map (x on every tile a robot cannot clean), for `--map`. */
function truthMap(scene: Scene): { room: string; cols: number; rows: number; cells: string[] } {
  return { room: scene.name, cols: scene.room.cols, rows: scene.room.rows, cells: truthRows(scene) };
}

/**
 * The best lane route of an empty room from a corner start (what "within 3 % of the bound's best lane
 * route" is measured against): lanes along rows or columns, swept to and fro from the start's corner
 * (turning onto the lane axis first if needed: one turn, backward moves make the direction free), then
 * the cheapest way from the last lane's end to the end tile. Null when the start is no corner.
 */
function bestLaneRoute(scene: Scene): number | null {
  const { cols, rows } = scene.room;
  const { col, row, facing } = scene.robot;
  if ((col !== 0 && col !== cols - 1) || (row !== 0 && row !== rows - 1)) return null;
  const map = TileMap.empty(cols, rows);
  const costs = { forward: 1, turn: 1, backward: 1 };
  let best = Infinity;
  for (const alongRows of [true, false]) {
    const lanes = alongRows ? rows : cols;
    const length = alongRows ? cols : rows;
    const turnFirst = (facing === "e" || facing === "w") === alongRows ? 0 : 1;
    // lane i runs away from the start's side when i is even; the last one ends on the far or near side
    const far = lanes % 2 === 1;
    const endAlong = far ? length - 1 - (alongRows ? col : row) : alongRows ? col : row;
    const lastLane = alongRows ? (row === 0 ? rows - 1 : 0) : col === 0 ? cols - 1 : 0;
    const heading = ((): Pose["facing"] => {
      const forwardAway = alongRows ? (col === 0 ? "e" : "w") : row === 0 ? "s" : "n";
      const back = { e: "w", w: "e", n: "s", s: "n" } as const;
      return far ? forwardAway : back[forwardAway];
    })();
    const last: Pose = alongRows
      ? { col: endAlong, row: lastLane, facing: heading }
      : { col: lastLane, row: endAlong, facing: heading };
    const reversed = { e: "w", w: "e", n: "s", s: "n" } as const;
    const tail = Math.min(
      ...[last, { ...last, facing: reversed[last.facing] }].map(
        (p) => plan(map, p, scene.end, costs)?.cost ?? Infinity,
      ),
    );
    best = Math.min(best, turnFirst + cols * rows - 1 + 2 * (lanes - 1) + tail);
  }
  return best;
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
    "bound",
    "×bound",
    "floor",
    "×floor",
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
      String(r.bound.moves),
      fixed(x.moves.total / r.bound.moves),
      // the floor is for runs without a map: only the first run is judged by it
      r.floor === null ? "" : String(r.floor.moves),
      r.floor === null || r.strategy !== "default" ? "" : fixed(x.moves.total / r.floor.moves),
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
    else if (d.kind === "furnished")
      out.push({
        what: `${file}: default ≤ 0.6× seed's moves (${d.kind})`,
        met: ratio <= 0.6,
        detail: `${d.result.moves.total} vs ${s.result.moves.total} (×${fixed(ratio)}; limit ${Math.floor(0.6 * s.result.moves.total)})`,
      });
    const old = FIGURES_2018[file];
    if (d.kind === "furnished" && old?.moves !== undefined)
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
  for (const r of rows.filter(isWallTimed)) {
    const runs = r.wallRunsMs ?? [r.result.wallTimeMs];
    const ms = median(runs);
    out.push({
      what: `${r.file} (default, first run) simulates to the end in ≤ 1 s wall (median of ${runs.length} runs)`,
      met: ms <= 1000 && ["done", "stopped"].includes(r.result.outcome),
      detail: `${fixed(ms / 1000)} s (${runs.map((v) => fixed(v / 1000)).join(", ")}; ${r.result.outcome})`,
    });
  }
  return out;
}

const median = (v: number[]): number => {
  const s = [...v].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length === 0
    ? NaN
    : s.length % 2
      ? (s[m] as number)
      : ((s[m - 1] as number) + (s[m] as number)) / 2;
};

/** Issue 13's targets: the distance to the floor, per scene and over the generated rooms. */
function floorTargets(
  rows: Row[],
  generated: GeneratedRow[],
  scenes: Map<string, Scene>,
  tour: TourTimings | null,
  /** per static scene: the most rechecks one of its static objects cost on a first run */
  rechecks: Map<string, number>,
): Target[] {
  const out: Target[] = [];
  const get = (file: string, s: Strategy) => rows.find((r) => r.file === file && r.strategy === s);
  for (const file of [...new Set(rows.map((r) => r.file))]) {
    const first = get(file, "default");
    const known = get(file, "map");
    const seed = get(file, "seed");
    if (!first || first.result.outcome === "refused") continue;
    const bound = first.bound.moves;
    const moves = first.result.moves.total;
    if (known)
      out.push({
        what: `${file}: with the true map ≤ 1.25× the bound`,
        met: known.result.moves.total <= 1.25 * bound,
        detail: `${known.result.moves.total} vs bound ${bound} (×${fixed(known.result.moves.total / bound)})`,
      });
    if (first.kind === "mobile") {
      const { cleaned, reachable } = first.result.cells;
      out.push({
        what: `${file}: mobile, first run cleans 100 % and ≤ 1.5× the bound`,
        met: cleaned === reachable && moves <= 1.5 * bound,
        detail: `${cleaned}/${reachable}, ${moves} vs bound ${bound} (×${fixed(moves / bound)})`,
      });
      if (first.scene === "mobile-8x8")
        out.push({ what: `${file}: mobile-8x8 ≤ 85 moves`, met: moves <= 85, detail: `${moves}` });
      continue;
    }
    const floor = first.floor?.moves ?? bound;
    // judged by 1.45× the bound on every scene: the floor (docs/performance.md, "The first-run floor") is
    // under 1.45× the bound on each, so it shows no scene's target impossible
    const blind = first.blindFloor === null ? "" : `, name-blind floor ${first.blindFloor}`;
    out.push({
      what: `${file}: first run ≤ 1.45× the bound`,
      met: moves <= 1.45 * bound,
      detail: `${moves} vs bound ${bound} (×${fixed(moves / bound)}; floor ${floor}, ×${fixed(moves / floor)} the floor${blind})`,
    });
    if (seed)
      out.push({
        what: `${file}: first run never worse than seed`,
        met: moves <= seed.result.moves.total,
        detail: `${moves} vs ${seed.result.moves.total}`,
      });
    const scene = scenes.get(file);
    const lanes = first.kind === "empty" && scene ? bestLaneRoute(scene) : null;
    if (lanes !== null)
      out.push({
        what: `${file}: empty room within 3 % of the best lane route`,
        met: moves <= 1.03 * lanes,
        detail: `${moves} vs ${lanes} (bound ${bound}; ×${fixed(moves / lanes, 3)})`,
      });
  }
  // the floor is proved for every run that is sure to clean the room (names read or not): a first run below
  // it means the proof is wrong or the run would miss a tile in a room it cannot tell from this one
  const below = [
    ...rows
      .filter((r) => r.strategy === "default" && r.floor !== null && r.result.moves.total < r.floor.moves)
      .map((r) => `${r.file} ${r.result.moves.total} < ${r.floor?.moves}`),
    ...generated
      .filter((g) => !g.ball && g.runs.default.moves < g.floor)
      .map((g) => `${g.scene} ${g.runs.default.moves} < ${g.floor}`),
  ];
  const judged = rows.filter((r) => r.strategy === "default" && r.floor !== null).length;
  out.push({
    what: "every first run at or above its first-run floor (scenes of lasting furniture, generated furnished rooms)",
    met: below.length === 0,
    detail:
      below.length === 0
        ? `${judged} scenes and ${generated.filter((g) => !g.ball).length} rooms`
        : below.join(", "),
  });
  for (const [file, n] of rechecks)
    out.push({
      what: `${file}: a static object met once costs at most one recheck (first run)`,
      met: n <= 1,
      detail: `at most ${n} rechecks of one object`,
    });
  const furnished = generated.filter((g) => !g.ball);
  const ratio = (g: GeneratedRow, s: Strategy) => g.runs[s].moves / g.bound;
  if (furnished.length > 0) {
    const withMap = furnished.map((g) => ratio(g, "map"));
    const firstRun = furnished.map((g) => ratio(g, "default"));
    out.push({
      what: `${furnished.length} generated furnished rooms: with the true map, median ≤ 1.15× the bound`,
      met: median(withMap) <= 1.15,
      detail: `median ×${fixed(median(withMap))}, worst ×${fixed(Math.max(...withMap))}`,
    });
    const overFloor = furnished.map((g) => g.runs.default.moves / g.floor);
    const floors = furnished.map((g) => g.floor / g.bound);
    const blindFloors = furnished.map((g) => g.blindFloor / g.bound);
    out.push({
      what: `${furnished.length} generated furnished rooms: first run, median ≤ 1.3× the bound`,
      met: median(firstRun) <= 1.3,
      detail: `median ×${fixed(median(firstRun))}, worst ×${fixed(Math.max(...firstRun))}; first run ÷ floor median ×${fixed(median(overFloor))}, worst ×${fixed(Math.max(...overFloor))}; floor median ×${fixed(median(floors))} the bound (name-blind floor ×${fixed(median(blindFloors))})`,
    });
    const clumsy = furnished.filter((g) => g.staticRechecksMax > 1);
    out.push({
      what: `${furnished.length} generated furnished rooms: a static object met once costs at most one recheck`,
      met: clumsy.length === 0,
      detail: clumsy.length === 0 ? "in every room" : `more in ${clumsy.map((g) => g.scene).join(", ")}`,
    });
    const worse = furnished.filter((g) => g.runs.default.moves > g.runs.seed.moves);
    out.push({
      what: `${furnished.length} generated furnished rooms: first run never worse than seed`,
      met: worse.length === 0,
      detail: worse.length === 0 ? "never" : `worse in ${worse.map((g) => g.scene).join(", ")}`,
    });
  }
  const mobile = generated.filter((g) => g.ball);
  if (mobile.length > 0) {
    const cleaned = mobile.reduce((a, g) => a + g.runs.default.cleaned, 0);
    const reachable = mobile.reduce((a, g) => a + g.runs.default.reachable, 0);
    const short = mobile.filter((g) => g.runs.default.cleaned < g.runs.default.reachable).length;
    out.push({
      what: `${mobile.length} generated rooms with a ball: ≥ 99.5 % of the reachable tiles`,
      met: cleaned >= 0.995 * reachable,
      detail: `${cleaned} of ${reachable} (${pct(cleaned, reachable)}); ${short} rooms lose tiles`,
    });
    const ratios = mobile.map((g) => ratio(g, "default"));
    // the median, as every other target over the generated rooms: each public mobile scene is judged on its
    // own above, and these rooms' worst is a furnished room's worst first run (×2.35 without its ball) plus a ball
    out.push({
      what: `${mobile.length} generated rooms with a ball: median ≤ 1.5× the bound`,
      met: median(ratios) <= 1.5,
      detail: `median ×${fixed(median(ratios))}, worst ×${fixed(Math.max(...ratios))}`,
    });
  }
  if (tour) {
    out.push({
      what: "a full known-map coverage plan of the furnished 50×50 room ≤ 50 ms",
      met: tour.planMs <= 50,
      detail: `median ${tour.planMs} ms wall of ${tour.planRuns.length} (${tour.planRuns.join(", ")}; CPU ${tour.planCpuMs} ms), ${tour.moves} moves`,
    });
    out.push({
      what: "a repair of that plan after an obstacle is found on the way ≤ 5 ms (p99)",
      met: tour.repairP99Ms <= 5,
      detail: `p99 ${tour.repairP99Ms} ms over ${tour.repairs} repairs (${tour.repairRounds} drives of the same tour), max ${tour.repairMaxMs} ms`,
    });
  }
  return out;
}

/**
 * The generated rooms (pure session + World: first run, with the true map, seed), `count` of each kind,
 * spread over `workers` child processes (each room is pure and on its own; the rows come back in order).
 */
async function runGenerated(count: number, workers: number): Promise<GeneratedRow[]> {
  const jobs = [false, true].flatMap((ball) =>
    Array.from({ length: count }, (_, i) => ({ seed: i + 1, ball })),
  );
  // no rooms, no child processes: two idle tsx starts beside `--only`'s scenes were seconds of CPU on 2 cores
  if (workers <= 1 || jobs.length === 0) return jobs.map((j) => runGeneratedRoom(j.seed, j.ball));
  const slices = Array.from({ length: workers }, (_, w) => jobs.filter((_, i) => i % workers === w));
  const done = await Promise.all(
    slices.map(
      (slice) =>
        new Promise<GeneratedRow[]>((resolve, reject) => {
          const rows: GeneratedRow[] = [];
          // a child process (it inherits tsx's loader through execArgv; a worker thread would not)
          const worker = fork(WORKER, [JSON.stringify(slice)], {
            stdio: ["ignore", "inherit", "inherit", "ipc"],
          });
          worker.on("message", (row: GeneratedRow) => rows.push(row));
          worker.on("error", reject);
          worker.on("exit", (code) =>
            code === 0 ? resolve(rows) : reject(new Error(`a bench worker exited with ${code}`)),
          );
        }),
    ),
  );
  const key = (r: GeneratedRow) => `${r.ball ? 1 : 0}-${r.scene}`;
  const byKey = new Map(done.flat().map((r) => [key(r), r]));
  return jobs.map(
    (j) => byKey.get(`${j.ball ? 1 : 0}-${j.ball ? "mobile" : "furnished"}-${j.seed}`) as GeneratedRow,
  );
}

/** The known-map planner's timings on `file` (tourTimings), measured in a child process of their own. */
function tourTimingsApart(file: string): Promise<TourTimings> {
  return new Promise((resolve, reject) => {
    let timings: TourTimings | null = null;
    const worker = fork(TOUR_WORKER, [file], { stdio: ["ignore", "inherit", "inherit", "ipc"] });
    worker.on("message", (t: TourTimings) => (timings = t));
    worker.on("error", reject);
    worker.on("exit", (code) =>
      code === 0 && timings !== null
        ? resolve(timings)
        : reject(new Error(`the tour timing worker exited with ${code} (${timings ? "" : "no "}timings)`)),
    );
  });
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

/**
 * How fast the simulator runs: simulated seconds per wall-clock second for a 40×40 room with 10 moving
 * obstacles and a few static ones, the robot driving until it bumps, turning, and driving again, snapshots
 * included (as the viewer stream takes them). Target: at least 1000×.
 *
 *   npx tsx tests/bench/sim.bench.ts [simulated minutes, default 60]
 */
import { performance } from "node:perf_hooks";
import { VirtualClock } from "../../shared/clock.js";
import { parseScene } from "../../shared/scene.js";
import { SimRunner } from "../../sim/SimRunner.js";
import { World } from "../../sim/World.js";
import { seededRandom } from "../helpers/seededRandom.js";

const SIZE = 40;
const TARGET = 1000;

function benchScene() {
  const rnd = seededRandom(2018);
  const at = (max: number) => 2 + Math.floor(rnd() * (max - 4));
  const movingObstacles = Array.from({ length: 10 }, (_, i) => ({
    name: `ball-${i}`,
    w: 0.6,
    h: 0.6,
    speed: 0.3 + rnd(),
    path: [
      { x: at(SIZE), y: at(SIZE) },
      { x: at(SIZE), y: at(SIZE) },
      { x: at(SIZE), y: at(SIZE) },
    ],
  }));
  const staticObstacles = Array.from({ length: 12 }, (_, i) => ({
    name: `box-${i}`,
    x: at(SIZE),
    y: at(SIZE),
    w: 1 + Math.floor(rnd() * 3),
    h: 1,
  }));
  return parseScene({
    name: "bench-40x40",
    room: { cols: SIZE, rows: SIZE },
    robot: { col: 0, row: 0, facing: "s" },
    staticObstacles,
    movingObstacles,
  });
}

function run(simMs: number): { wallMs: number; events: number; snapshots: number; visited: number } {
  const clock = new VirtualClock(0);
  const runner = new SimRunner({ world: new World(benchScene()), clock });
  let events = 0;
  let snapshots = 0;
  let turns = 0;
  runner.onSnapshot(() => snapshots++);
  runner.onEvent((e) => {
    events++;
    if (
      e.type === "collision" ||
      (e.type === "moveDone" && (e.kind === "forward" || e.kind === "backward"))
    ) {
      runner.command({ kind: turns++ % 3 === 0 ? "turnLeft" : "turnRight", ms: 300 });
    } else if (e.type === "moveDone" && (e.kind === "turnLeft" || e.kind === "turnRight")) {
      runner.command({ kind: "forward", ms: turns % 5 === 0 ? 1500 : -1 });
    }
  });
  runner.start();
  runner.command({ kind: "forward", ms: -1 });
  const t0 = performance.now();
  clock.advance(simMs);
  const wallMs = performance.now() - t0;
  runner.stop();
  const visited = runner.world
    .visitedGrid()
    .join("")
    .split("")
    .filter((c) => c === "1").length;
  return { wallMs, events, snapshots, visited };
}

const minutes = Number(process.argv[2] ?? 60);
if (!(minutes > 0)) throw new RangeError(`simulated minutes must be > 0, got ${process.argv[2]}`);
run(60_000); // warm-up
const simMs = minutes * 60_000;
const r = run(simMs);
const ratio = simMs / r.wallMs;
process.stdout.write(
  `sim.bench: ${SIZE}×${SIZE} room, 10 moving obstacles: ${minutes} simulated min in ${r.wallMs.toFixed(0)} ms ` +
    `wall = ${Math.round(ratio)}× real time (target ≥ ${TARGET}×); ` +
    `${r.events} events, ${r.snapshots} snapshots, ${r.visited} tiles visited\n`,
);
if (ratio < TARGET) process.exitCode = 1;

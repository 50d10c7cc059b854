/**
 * `npm run bench:moves`: where the moves of first runs go, on the bench's generated rooms (pure session and
 * World, as `npm run bench` runs them, so the counts do not depend on the load). Every move is put down to
 * what it did (plannerMicro's MoveKinds: onto a new tile, over a cleaned one, a turn, a bump into an object
 * met for the first time, into a new tile of one met before, a recheck, a back-up), summed over the rooms,
 * beside the same rooms run with their true map; then first run ÷ lower bound (median, mean, worst) and
 * the tiles left uncleaned. It judges nothing and always exits 0 unless a run fails: it is the accounting
 * that docs/performance.md's "First runs: where the moves go" quotes.
 *
 *   npm run bench:moves [-- --from N] [--to N] [--ball | --walls] [--each]
 *
 * --from/--to pick the rooms (default 1 to 100, the bench's); --ball the rooms with a ball; --walls the rooms
 * with long thin walls (generatedWallRooms.ts: not the bench's, rooms like br-2018); --each adds a line per
 * room (its first-run moves by kind, and the bound).
 */
import { parseArgs } from "node:util";
import { firstRunFloor } from "../../server/cleaner/planner/firstRunFloor.js";
import { lowerBound } from "../../server/cleaner/planner/lowerBound.js";
import { reachableTiles } from "../../server/tools/groundTruth.js";
import { floorRoom } from "./floorRoom.js";
import { generateBenchScene } from "./generatedBenchRooms.js";
import { ROOM_RANGE_OPTIONS, roomRange } from "./roomRange.js";
import { generateWallScene } from "./generatedWallRooms.js";
import { runPlannerMicro, type MoveKinds } from "./plannerMicro.js";
import { truthRows } from "./runGeneratedRoom.js";

const KINDS: ReadonlyArray<[keyof MoveKinds, string]> = [
  ["newTile", "translations onto a tile not entered before"],
  ["overCleaned", "translations over tiles already entered"],
  ["turn", "turns"],
  ["firstBumpOfObject", "bumps of an object met for the first time"],
  ["firstBumpOfTile", "first bumps of a tile of an object met before"],
  ["recheck", "rechecks (bumps of a tile that object was bumped at)"],
  ["backUp", "back-ups onto the robot's tile after a bump"],
  ["afterLastNewTile", "(of all these: moves after the last new tile)"],
];

/** The median of `values` (not empty). */
function median(values: readonly number[]): number {
  const sorted = [...values].sort((a, b) => a - b);
  const mid = sorted.length / 2;
  return sorted.length % 2 === 1
    ? (sorted[Math.floor(mid)] ?? 0)
    : ((sorted[mid - 1] ?? 0) + (sorted[mid] ?? 0)) / 2;
}

/** Each kind summed over the runs. */
function total(runs: readonly MoveKinds[]): MoveKinds {
  const out = { ...runs[0] } as MoveKinds;
  for (const [k] of KINDS) out[k] = runs.reduce((n, r) => n + r[k], 0);
  return out;
}

function main(): void {
  const { values } = parseArgs({
    options: {
      ...ROOM_RANGE_OPTIONS,
      ball: { type: "boolean", default: false },
      walls: { type: "boolean", default: false },
      each: { type: "boolean", default: false },
    },
    strict: true,
  });
  if (values.ball && values.walls) throw new RangeError("--ball and --walls pick different rooms: give one");
  const { from, to } = roomRange(values.from, values.to);
  const firstRuns: MoveKinds[] = [];
  const mapRuns: MoveKinds[] = [];
  const ratios: number[] = [];
  // first run ÷ the first-run floor (rooms without a ball: the floor is claimed for lasting furniture only)
  const overFloor: number[] = [];
  let floors = 0;
  let moves = 0;
  let mapMoves = 0;
  let lost = 0;
  for (let seed = from; seed <= to; seed++) {
    const scene = values.walls ? generateWallScene(seed) : generateBenchScene(seed, values.ball);
    const reach = reachableTiles(scene);
    const bound = lowerBound({ tiles: reach.rows, start: scene.robot, end: scene.end }).moves;
    const run = runPlannerMicro(scene, "default");
    const mapped = runPlannerMicro(scene, "default", Infinity, truthRows(scene));
    if (run.capped || mapped.capped) throw new Error(`${scene.name}: a run did not end`);
    firstRuns.push(run.moveKinds);
    mapRuns.push(mapped.moveKinds);
    moves += run.moves;
    mapMoves += mapped.moves;
    lost += run.cells.reachable - run.cells.cleaned;
    ratios.push(run.moves / bound);
    if (!values.ball) {
      const floor = firstRunFloor(floorRoom(scene)).moves;
      floors += floor;
      overFloor.push(run.moves / floor);
    }
    if (values.each) {
      const kinds = KINDS.map(([k]) => `${k} ${run.moveKinds[k]}`).join(", ");
      process.stdout.write(`${scene.name}: ${run.moves} moves, bound ${bound}: ${kinds}\n`);
    }
  }
  const first = total(firstRuns);
  const withMap = total(mapRuns);
  const width = Math.max(...KINDS.map(([, label]) => label.length));
  const row = (label: string, a: number, b: number) =>
    `${label.padEnd(width)}  ${String(a).padStart(9)}  ${String(b).padStart(9)}  ${String(a - b).padStart(7)}\n`;
  process.stdout.write(`\n${"moves".padEnd(width)}  first run   with map     more\n`);
  for (const [k, label] of KINDS) process.stdout.write(row(label, first[k], withMap[k]));
  process.stdout.write(row("all", moves, mapMoves));
  const mean = ratios.reduce((a, b) => a + b, 0) / ratios.length;
  const kind = values.walls ? "wall" : values.ball ? "ball" : "furnished";
  process.stdout.write(
    `\n${kind} rooms ${from}-${to}: ${moves} moves; first run ÷ bound median ×${median(ratios).toFixed(4)}, mean ×${mean.toFixed(4)}, ` +
      `worst ×${Math.max(...ratios).toFixed(3)}; ${lost} reachable tiles not cleaned\n`,
  );
  if (overFloor.length > 0)
    process.stdout.write(
      `first-run floor ${floors} moves in all; first run ÷ floor median ×${median(overFloor).toFixed(4)}, ` +
        `worst ×${Math.max(...overFloor).toFixed(3)}\n`,
    );
}

main();

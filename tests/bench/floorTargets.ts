import type { Scene } from "../../shared/scene.js";
import type { Pose } from "../../shared/tiles.js";
import { plan } from "../../server/cleaner/planner/astar.js";
import { TileMap } from "../../server/cleaner/planner/TileMap.js";
import { fixed, median, pct, type Row, type Strategy, type Target } from "./benchRow.js";
import type { GeneratedRow } from "./runGeneratedRoom.js";
import type { TourTimings } from "./tourTimings.js";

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

/** Issue 13's targets: the distance to the floor, per scene and over the generated rooms. */
export function floorTargets(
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

import type { Scene } from "../../shared/scene.js";
import type { Pose } from "../../shared/tiles.js";
import {
  planTour,
  repairTour,
  type CoverageTour,
} from "../../server/cleaner/planner/coverage/coverageTour.js";
import { TileMap } from "../../server/cleaner/planner/TileMap.js";
import { percentile } from "../../server/tools/runSimulation.js";
import { truthRows } from "./runGeneratedRoom.js";

export interface TourTimings {
  /** the whole-route plan of the room from its start, ms: the median of `runs` after one warm-up */
  planMs: number;
  planRuns: number[];
  /** the same plans' CPU time (the process's, user + system), ms: what the machine's load does not inflate */
  planCpuMs: number;
  /** repairs after an obstacle is found on the way, over `repairRounds` drives of the same tour, ms */
  repairs: number;
  repairRounds: number;
  repairP99Ms: number;
  repairMaxMs: number;
  /** moves of the plan */
  moves: number;
}

/**
 * Times the known-map coverage planner alone on `scene` with its true map: the whole plan (issue 13: ≤ 50
 * ms on 50×50), and repairs: the tour is driven, and every `every` moves the tile it drives onto next is
 * made an obstacle (a chair that was not on the saved map), the tour repaired from there and driven on;
 * a repaired tour drives a few sweeps at a time, so reaching the end of them is a repair too. The drive is
 * the same every time (the planner is deterministic), so it is timed `rounds` times and the p99 taken over
 * all their repairs: over one drive's 37 repairs of the 50×50 room the p99 is the largest, and one pause of
 * the machine decides it (2.0 and 10.0 ms in two idle runs of the same code on Dec 18); over 3 drives it
 * was the second largest, still one garbage collection's (a 23 ms scavenge was seen); over 10 drives (370
 * repairs) it is the fourth largest, so a pause must hit four repairs to decide it.
 */
export function tourTimings(scene: Scene, runs = 5, every = 20, rounds = 10): TourTimings {
  const start: Pose = scene.robot;
  const base = TileMap.fromSaved(truthRows(scene)).visit(start);
  const planRuns: number[] = [];
  const planCpu: number[] = [];
  let tour: CoverageTour | null = null;
  for (let k = 0; k <= runs; k++) {
    const t0 = performance.now();
    const c0 = process.cpuUsage();
    tour = planTour(base, start, scene.end);
    const c = process.cpuUsage(c0);
    if (k > 0) planRuns.push(performance.now() - t0);
    if (k > 0) planCpu.push((c.user + c.system) / 1000);
  }
  if (tour === null) throw new Error(`${scene.name}: no tour planned`);
  const moves = tour.moves.length;
  const sorted = [...planRuns].sort((a, b) => a - b);
  const repairsMs: number[] = [];
  const planned = tour;
  for (let round = 0; round < rounds; round++) driveRepairing(planned);
  function driveRepairing(from: CoverageTour): void {
    let tour: CoverageTour | null = from;
    let map = base;
    let at = 0;
    let pose = start;
    for (let driven = 0; tour !== null && (at < tour.moves.length || tour.queued.length > 0); driven++) {
      if (at >= tour.moves.length) {
        // the repaired tour's driven part is done: the next sweeps are driven (the same repair)
        const t0 = performance.now();
        tour = repairTour(tour, at, map, pose, scene.end);
        repairsMs.push(performance.now() - t0);
        at = 0;
        continue;
      }
      const next = tour.poses[at] as Pose;
      const move = tour.moves[at];
      const onto = move === "w" || move === "s";
      if (
        onto &&
        driven % every === every - 1 &&
        !(next.col === scene.end.col && next.row === scene.end.row)
      ) {
        map = map.confirm(next);
        const t0 = performance.now();
        tour = repairTour(tour, at, map, pose, scene.end);
        repairsMs.push(performance.now() - t0);
        at = 0;
        continue;
      }
      pose = next;
      map = map.visit(pose);
      at++;
    }
  }
  const r = repairsMs.sort((a, b) => a - b);
  const round = (v: number) => Math.round(v * 1000) / 1000;
  return {
    planMs: round(sorted[sorted.length >> 1] ?? 0),
    planRuns: planRuns.map(round),
    planCpuMs: round([...planCpu].sort((a, b) => a - b)[planCpu.length >> 1] ?? 0),
    repairs: r.length,
    repairRounds: rounds,
    repairP99Ms: round(percentile(r, 0.99)),
    repairMaxMs: round(r[r.length - 1] ?? 0),
    moves,
  };
}

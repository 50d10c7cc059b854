import type { Scene } from "../../shared/scene.js";
import { firstRunFloor, nameBlindFloor } from "../../server/cleaner/planner/firstRunFloor.js";
import { reachableTiles } from "../../server/tools/groundTruth.js";
import { floorRoom } from "./floorRoom.js";
import { generateBenchScene } from "./generatedBenchRooms.js";
import { runPlannerMicro } from "./plannerMicro.js";

/** How a generated room ran: first run ("default"), with the true map ("map"), and seed. */
export type GeneratedStrategy = "default" | "map" | "seed";

/** One generated room: the bound and the moves/coverage of each way of running it. */
export interface GeneratedRow {
  scene: string;
  size: string;
  ball: boolean;
  bound: number;
  /** the first-run floor (firstRunFloor): no run without a map can do better */
  floor: number;
  /** the floor of runs that ignore object names (nameBlindFloor) */
  blindFloor: number;
  runs: Record<GeneratedStrategy, { moves: number; cleaned: number; reachable: number }>;
  /** the longest planning step of the run with the map (the whole-route plan is one of them), ms */
  mapPlanMaxMs: number;
  /** first run: the most rechecks any one static object cost (bumps of a tile it was already bumped at) */
  staticRechecksMax: number;
}

/** The scene's true map as a saved map's rows (x on every tile a robot cannot clean), for `--map`. */
export function truthRows(scene: Scene): string[] {
  return reachableTiles(scene).rows.map((l) => l.replace(/0/g, "x").replace(/1/g, "0"));
}

/** The most rechecks one of the scene's static objects cost in a run (its rechecksByObject). */
export function staticRechecks(scene: Scene, rechecksByObject: Record<string, number>): number {
  return Math.max(0, ...scene.staticObstacles.map((o) => rechecksByObject[o.name] ?? 0));
}

/** Generated room `seed` (with a ball or not) through the pure session + World, the three ways. */
export function runGeneratedRoom(seed: number, ball: boolean): GeneratedRow {
  const scene = generateBenchScene(seed, ball);
  const room = floorRoom(scene);
  const floor = firstRunFloor(room);
  const bound = floor.bound.moves;
  let mapPlanMaxMs = 0;
  let staticRechecksMax = 0;
  const one = (s: GeneratedStrategy) => {
    const r =
      s === "map" ? runPlannerMicro(scene, "default", Infinity, truthRows(scene)) : runPlannerMicro(scene, s);
    if (s === "map") mapPlanMaxMs = r.planner.maxMs;
    if (s === "default") staticRechecksMax = staticRechecks(scene, r.rechecksByObject);
    return { moves: r.moves, cleaned: r.cells.cleaned, reachable: r.cells.reachable };
  };
  const runs = {
    default: one("default"),
    map: one("map"),
    seed: ball ? { moves: 0, cleaned: 0, reachable: 0 } : one("seed"),
  };
  return {
    scene: scene.name,
    size: `${scene.room.cols}x${scene.room.rows}`,
    ball,
    bound,
    floor: floor.moves,
    blindFloor: nameBlindFloor(room).moves,
    runs,
    mapPlanMaxMs,
    staticRechecksMax,
  };
}

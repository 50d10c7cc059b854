import type { Scene } from "../../shared/scene.js";
import type { FirstRunFloor } from "../../server/cleaner/planner/firstRunFloor.js";
import type { LowerBound } from "../../server/cleaner/planner/lowerBound.js";
import type { SimulationResult } from "../../server/tools/runSimulation.js";

// What `npm run bench` measures per scene and judges its targets by (cleaner.bench.ts).

export const STRATEGIES = ["default", "seed"] as const;
/** "map": the default strategy with the room's true map given, as a second run has it */
export type Strategy = (typeof STRATEGIES)[number] | "map";

export type Kind = "empty" | "furnished" | "mobile";

export interface Row {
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
export const WALL_RUNS = 3;

/** The row the ≤ 1 s wall line is about: the furnished 20×20 room's first run. */
export const isWallTimed = (r: Row): boolean =>
  r.size === "20x20" && r.kind === "furnished" && r.strategy === "default";

export interface Target {
  what: string;
  met: boolean;
  detail: string;
}

export function kindOf(scene: Scene): Kind {
  if (scene.movingObstacles.length > 0) return "mobile";
  return scene.staticObstacles.length > 0 ? "furnished" : "empty";
}

export const pct = (a: number, b: number) => (b === 0 ? "-" : `${((100 * a) / b).toFixed(1)}%`);
export const fixed = (v: number, d = 2) => v.toFixed(d);

export const median = (v: number[]): number => {
  const s = [...v].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length === 0
    ? NaN
    : s.length % 2
      ? (s[m] as number)
      : ((s[m - 1] as number) + (s[m] as number)) / 2;
};

import type { Cell, Pose } from "../../../../shared/tiles.js";
import type { Path } from "../Path.js";
import { TILE_CODE, type TileMap } from "../TileMap.js";
import { planTour, repairTour, type CoverageTour, type TourOptions } from "./coverageTour.js";

const { free: ZERO, clean: CLEAN } = TILE_CODE;

/** A tour being driven: the robot has done its first `at` moves. */
export interface TourProgress {
  readonly tour: CoverageTour;
  readonly at: number;
  /** how the tour came about at this step: followed, repaired or planned anew (for tests and the bench) */
  readonly how: "followed" | "repaired" | "planned";
}

function samePose(a: Pose | undefined, b: Pose): boolean {
  return a !== undefined && a.col === b.col && a.row === b.row && a.facing === b.facing;
}

/**
 * How far from the expected move the robot may be found on the tour and still follow it: one move back (its
 * last move bumped into something and did not happen) or one on (the tile ahead was entered by another rule,
 * a recheck of a suspect the tour drives onto).
 */
const RESYNC = 1;

/**
 * The index of the tour's next move for a robot at `pose`: `at` when it stands where the tour expects, else
 * the nearest index within RESYNC moves whose expected pose it stands on; null when it is off the tour.
 */
export function tourIndex(progress: TourProgress, pose: Pose): number | null {
  const { tour, at } = progress;
  const expectedAt = (k: number) => (k === 0 ? tour.start : tour.poses[k - 1]);
  for (let d = 0; d <= RESYNC; d++)
    for (const k of d === 0 ? [at] : [at - d, at + d])
      if (k >= 0 && k <= tour.moves.length && samePose(expectedAt(k), pose)) return k;
  return null;
}

/** Whether the tour's next move for a robot at `pose` is forward onto the tile ahead (the robot is on it). */
export function tourGoesAhead(progress: TourProgress | null | undefined, pose: Pose): boolean {
  const at = progress ? tourIndex(progress, pose) : null;
  return at !== null && progress?.tour.moves[at] === "w";
}

/** Whether the tour's move `at` can still be driven on `map`: the tile it drives onto is 0 or 1. */
function drivable(map: TileMap, tour: CoverageTour, at: number): boolean {
  const move = tour.moves[at];
  const to = tour.poses[at];
  if (move === undefined || to === undefined) return false;
  if (move === "a" || move === "d") return true;
  const code = map.cells.charCodeAt(to.row * map.cols + to.col);
  return code === ZERO || code === CLEAN;
}

/**
 * The tour's moves from `at` up to the first one that enters a 0 (the goal), or null when no 0 is left on it.
 */
function nextLeg(map: TileMap, tour: CoverageTour, at: number): { goal: Cell; path: Path } | null {
  for (let k = at; k < tour.moves.length; k++) {
    const m = tour.moves[k];
    const p = tour.poses[k] as Pose;
    if ((m === "w" || m === "s") && map.cells.charCodeAt(p.row * map.cols + p.col) === ZERO) {
      const moves = tour.moves.slice(at, k + 1);
      return {
        goal: { col: p.col, row: p.row },
        path: { moves, poses: tour.poses.slice(at, k + 1), cost: moves.length },
      };
    }
  }
  return null;
}

/**
 * The whole-route step of the default strategy: follow the tour while the robot stands where the tour
 * expects it and the next move is still open; else repair it from where the robot stands (a bump, a
 * detour for a recheck, an obstacle learnt on the way), or plan it anew with `options.replan`; with no
 * tour yet, plan one. Returns the leg to the
 * next 0 and the progress to remember (at + 1: the session sends one move, then asks again), or null when
 * the tour has no 0 left to clean (the strategy's other rules decide then).
 */
export function followTour(
  progress: TourProgress | null | undefined,
  map: TileMap,
  pose: Pose,
  end: Cell,
  options: TourOptions,
): { leg: { goal: Cell; path: Path }; progress: TourProgress } | null {
  let current: TourProgress | null = null;
  const plan = (): void => {
    const fresh = planTour(map, pose, end, options);
    if (fresh) current = { tour: fresh, at: 0, how: "planned" };
  };
  if (progress) {
    const { tour } = progress;
    const at = tourIndex(progress, pose);
    if (at !== null && drivable(map, tour, at)) current = { tour, at, how: "followed" };
    else if (options.replan) plan();
    else {
      const mended = repairTour(tour, at ?? progress.at, map, pose, end, options);
      if (mended) current = { tour: mended, at: 0, how: "repaired" };
    }
  } else plan();
  if (current === null) return null;
  const leg = nextLeg(map, current.tour, current.at);
  if (leg === null) return null;
  return { leg, progress: { ...current, at: current.at + 1 } };
}

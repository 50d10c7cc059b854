import type { RoomInfo } from "../../../../shared/scene.js";
import type { Cell, Pose } from "../../../../shared/tiles.js";
import type { ObstacleLedger } from "../ObstacleLedger.js";
import type { MoveCosts, Path } from "../Path.js";
import type { TileMap } from "../TileMap.js";
import type { TourProgress } from "../coverage/followTour.js";
import type { LanePlan } from "./lanePlan.js";
import type { RecheckPolicy } from "./RecheckPolicy.js";

/** A plan being driven to its end: `path` starts at `from`, and leads to `goal`. */
export interface Route {
  readonly from: Pose;
  readonly goal: Cell;
  readonly path: Path;
}

/** What a strategy carries from one decision to the next, besides the map. */
export interface StrategyMemory {
  readonly ledger: ObstacleLedger;
  /** 2018's overrideCleanStatus: the remaining 0/p tiles were given up as inaccessible */
  readonly gaveUp: boolean;
  /** the plan being followed, for a strategy that drives a plan to its end (2018 did) */
  readonly route?: Route | null;
  /** the sweep order of the run, for a strategy that sweeps lanes (chosen at the run's first decision) */
  readonly lanes?: LanePlan | null;
  /** the whole-route tour being driven over the known map (issue 13), for a strategy that plans one */
  readonly tour?: TourProgress | null;
  /** the goal a rollout chose over the rules' own (a tile index): driven to while it is still a 0 */
  readonly target?: number | null;
  /** the run began with obstacles known (a saved map): the tour may back onto tiles not cleaned yet */
  readonly mapKnown?: boolean;
  /** decisions taken since the map last changed, on `cells` (default strategy's guard against going round) */
  readonly stall?: { readonly cells: string; readonly decisions: number } | null;
}

export interface StrategyInput {
  readonly map: TileMap;
  readonly pose: Pose;
  readonly room: RoomInfo;
  readonly memory: StrategyMemory;
  /** the session's clock, for recheck back-off */
  readonly now: number;
  /**
   * ms the robot stands into the tile ahead, where a bump stopped it (Session.partway; absent: 0): it
   * backs up before a turn, a move a plan that starts backward does not need
   */
  readonly partway?: number;
}

export type StrategyDecision =
  /** drive `path` to `goal` (a 0 to clean, or a p to re-check) */
  | { kind: "goal"; goal: Cell; path: Path }
  /** only back-off rechecks are left: try again at `until` */
  | { kind: "wait"; until: number }
  /** nothing reachable is left to clean: head for the end-point */
  | { kind: "done" };

/** A decision, with the map and memory it was taken on (a strategy may recheck tiles or give up). */
export interface Outcome<D> {
  map: TileMap;
  memory: StrategyMemory;
  decision: D;
}

export type StrategyOutcome = Outcome<StrategyDecision>;

export type EndDecision =
  | { kind: "goal"; goal: Cell; path: Path }
  | { kind: "wait"; until: number }
  /** R-Obstacle: no way to the end-point, even after every suspected tile was re-checked */
  | { kind: "blocked" };

/** The way to the end-point, with the map and memory it was found on. */
export type EndOutcome = Outcome<EndDecision>;

/** Chooses where the robot cleans next. Pure: called after every move with the current map and pose. */
export interface GoalStrategy {
  readonly name: "default" | "seed";
  readonly costs: MoveCosts;
  readonly rechecks: RecheckPolicy;
  /**
   * After a bump: "always" backs up at once, for the time the forward move ran, 0 ms when the robot never
   * left its tile (the sim answers a 0 ms move at once, without moving), as the 2018 cleaner did; "moved"
   * backs up only when the robot left its tile, and only before a move other than the same move resumed
   * (session/onCollision.ts, driveOn.ts).
   */
  readonly realign: "always" | "moved";
  next(input: StrategyInput): StrategyOutcome;
  /** once `next` said done: the way to the end-point (R-End), or blocked (R-Obstacle) */
  toEnd(input: StrategyInput): EndOutcome;
}

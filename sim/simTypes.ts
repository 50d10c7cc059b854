import type { Scene } from "../shared/scene.js";
import type { Facing } from "../shared/tiles.js";

/** The four motions of the 2018 robot; a halt is not a motion, it ends one. */
export type TranslationKind = "forward" | "backward";
export type TurnKind = "turnLeft" | "turnRight";
export type MotionKind = TranslationKind | TurnKind;
/** Everything a command can be; a halt ends with a moveDone of its own, so every command gets an answer. */
export type CommandKind = MotionKind | "halt";

/**
 * A command to the simulated robot. `ms` is the duration; on a translation `ms < 0` means "until a collision
 * or a halt". A turn is always 90° over `ms`. `id` is echoed by the events that end the motion. `concurrent`
 * is the 2018 rule: the motion may run alongside the other one (a turn while moving, a move while turning)
 * instead of being refused.
 */
export type WorldCommand =
  | { kind: TranslationKind; ms: number; id?: number; concurrent?: boolean }
  | { kind: TurnKind; ms: number; id?: number; concurrent?: boolean }
  | { kind: "halt"; id?: number };

export type SonarAxis = "x" | "y";

/** Why a motion ended before its time: a halt, or a newer translation that replaced it. */
export type Interruption = "halt" | "replaced";

/**
 * What the world reports, each stamped with the simulated time `at` (ms). Every commanded motion ends with
 * exactly one of `moveDone` (possibly `interrupted`), `collision` or `ignored`; a halt answers with its own
 * `moveDone` (kind "halt"), after the `moveDone` of the translation it interrupted, if any.
 */
export type SimEvent =
  | {
      type: "moveDone";
      at: number;
      id?: number;
      kind: CommandKind;
      /** how long the motion ran, ms (0 for a halt) */
      elapsedMs: number;
      interrupted?: Interruption;
    }
  | {
      type: "collision";
      at: number;
      /** the obstacle's scene name, or "floor-border" */
      objectName: string;
      id?: number;
      kind: TranslationKind;
      /** how long the move ran before it stopped: the same move backward for this long undoes it exactly */
      elapsedMs: number;
    }
  | { type: "sonar"; at: number; name: string; distance: number | null; axis: SonarAxis }
  | { type: "ignored"; at: number; id?: number; kind: MotionKind; reason: string };

/** The robot's ground-truth pose: centre in tile units, heading in degrees clockwise from north. */
export interface WorldPose {
  x: number;
  y: number;
  heading: number;
  /** during a turn, the facing it started from: it changes when the turn ends */
  facing: Facing;
  col: number;
  row: number;
}

export interface SonarReadout {
  name: string;
  distance: number | null;
  axis: SonarAxis;
}

/**
 * A world at rest, whole: what a recording starts from (sim/RunReplayer.ts). Only a robot at rest can be
 * captured: a running motion's state is not part of it.
 */
export interface WorldRestState {
  /** sim time, ms */
  t: number;
  /** robot centre, tiles */
  x: number;
  y: number;
  facing: Facing;
  /** rows of 0/1 as World.visitedGrid() gives them */
  visited: string[];
  /** each sonar's last report and its time (null: the initial state, never reported) */
  sonars: Array<{ name: string; reported: number | null; reportedAt: number | null }>;
}

/**
 * What a SimRunner puts into its World at sim time t: a command, bringing it forward to t, a carry-back or a
 * room switch (both start the room over at sim time 0).
 */
export type SimInput =
  | { type: "command"; t: number; cmd: WorldCommand }
  | { type: "advance"; t: number }
  | { type: "carryBack"; t: number }
  | { type: "loadScene"; t: number; scene: Scene };

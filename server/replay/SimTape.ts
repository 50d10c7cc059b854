import type { RunFile, TimelineEntry } from "../../shared/runFile.js";
import type { Scene } from "../../shared/scene.js";
import type { SimRunner } from "../../sim/SimRunner.js";
import type { SimInput, WorldRestState } from "../../sim/simTypes.js";

/** The world part of a run file, cut from a tape. */
export interface TapeCut {
  /** the room at the tape's base */
  scene: Scene;
  world: NonNullable<RunFile["world"]>;
  timeline: TimelineEntry[];
  visitedGrid: string[];
  finalPose: RunFile["result"]["finalPose"];
}

/**
 * Everything that goes into one SimRunner's World and comes out of it, from a starting state on: the tape a
 * run file is cut from. Between runs it keeps only the inputs since the last command given to a world at
 * rest (taking the world's state there as its new base), so it stays small however long the sim runs;
 * `hold()` keeps the base while a run is recorded, `release()` lets it move on again.
 *
 * Check points matter (the World is evaluated at each one), so each time the runner brings a moving world
 * forward is kept; while the robot is at rest nothing can happen to it and those are left out.
 */
export class SimTape {
  private base: WorldRestState | null;
  private scene: Scene;
  private entries: TimelineEntry[] = [];
  private holding = false;
  /** a room switch while holding: what follows belongs to another room, this recording cannot be replayed */
  private broken = false;
  private readonly detach: Array<() => void> = [];

  constructor(private readonly runner: SimRunner) {
    this.base = runner.world.restState();
    this.scene = runner.world.scene;
  }

  start(): void {
    this.detach.push(
      this.runner.onInput((input) => this.onInput(input)),
      this.runner.onEvent((event) => this.push({ type: "event", t: this.runner.simTime(), event })),
    );
  }

  stop(): void {
    for (const off of this.detach.splice(0)) off();
  }

  /** Sim time now: the time of an entry noted now. */
  now(): number {
    return this.runner.simTime();
  }

  /**
   * Keep the base from now on (a run begins); false when the tape has none yet (the robot never rested). A
   * world at rest now is the base itself: without that the base stayed where the last command at rest
   * before the previous run put it (runs give their commands while holding), so every recording held every
   * run since boot, and a long uptime grew the tape without end.
   */
  hold(): boolean {
    if (!this.holding) this.rebase();
    this.holding = this.base !== null;
    this.broken = false;
    return this.holding;
  }

  release(): void {
    this.holding = false;
  }

  isHolding(): boolean {
    return this.holding;
  }

  /** Note something from outside the world (START, a reading, what the cleaner believes) at sim time now. */
  note(entry: TimelineEntry): void {
    if (this.holding) this.push(entry);
  }

  /** The tape from its base to now, and the world as it is now; null when it has no base (or lost it). */
  cut(): TapeCut | null {
    if (!this.base || this.broken) return null;
    const world = this.runner.world;
    const pose = world.pose();
    return {
      scene: this.scene,
      world: { stepMs: world.step, robotSpeed: world.robotSpeed, base: this.base },
      timeline: [...this.entries],
      visitedGrid: world.visitedGrid(),
      finalPose: { x: pose.x, y: pose.y, heading: pose.heading, facing: pose.facing },
    };
  }

  private onInput(input: SimInput): void {
    const world = this.runner.world;
    switch (input.type) {
      case "command":
      case "carryBack":
        if (!this.holding) this.rebase();
        this.push(input.type === "command" ? { type: "command", t: input.t, cmd: input.cmd } : input);
        return;
      case "advance":
        if (world.isMoving() && input.t > world.time()) this.push(input);
        return;
      case "loadScene":
        // another room from here on: no base until the next command at rest (Scene switches are refused
        // while cleaning, so a recording lost this way is one whose START was still on its way)
        if (this.holding) this.broken = true;
        this.base = null;
        this.entries = [];
        return;
    }
  }

  /** A world at rest becomes the base, and what came before it is let go. */
  private rebase(): void {
    const world = this.runner.world;
    const rest = world.restState();
    if (!rest) return;
    this.base = rest;
    this.scene = world.scene;
    this.entries = [];
  }

  private push(entry: TimelineEntry): void {
    if (this.base) this.entries.push(entry);
  }
}

import type { Scene } from "../shared/scene.js";
import { ROBOT_SPEED } from "../shared/robot.js";
import type { SimSnapshot } from "../shared/state.js";
import { Colliders } from "./Colliders.js";
import { RobotKinematics } from "./RobotKinematics.js";
import type { SimEvent, SonarReadout, WorldCommand, WorldPose, WorldRestState } from "./simTypes.js";
import { SonarBank } from "./SonarBank.js";
import { VisitedGrid } from "./VisitedGrid.js";

export interface WorldOptions {
  /** tiles per second; default ROBOT_SPEED */
  robotSpeed?: number;
  /** fixed physics step, ms of sim time; default 10 */
  stepMs?: number;
}

/**
 * The simulated room: robot kinematics, collisions and sonars as a pure function of the scene and the timed
 * command sequence (no clock, no timers, no I/O). Sim time starts at 0 and moves only through `advanceTo`
 * and `command`. While the robot moves, the world is evaluated at check points: every multiple of `stepMs`,
 * each motion's exact end, each command time and each `advanceTo` target. At rest nothing can happen to the
 * robot, so idle time is skipped in one jump. The event rules are in sim/README.md.
 */
export class World {
  private readonly stepMs: number;
  private readonly speed: number;
  private readonly hitTest: (x0: number, y0: number, x1: number, y1: number, t: number) => string | null;
  // Replaced as a whole by a carry-back or a new scene (`install`), never changed piecemeal from outside;
  // assigned by `install` from the constructor.
  private sceneNow!: Scene;
  private robot!: RobotKinematics;
  private colliders!: Colliders;
  private sonars!: SonarBank;
  private visited!: VisitedGrid;
  private now = 0;
  private pending: SimEvent[] = [];

  constructor(scene: Scene, options: WorldOptions = {}) {
    this.speed = options.robotSpeed ?? ROBOT_SPEED;
    this.stepMs = options.stepMs ?? 10;
    if (!(this.speed > 0 && Number.isFinite(this.speed)))
      throw new RangeError(`robotSpeed must be > 0, got ${this.speed}`);
    if (!(this.stepMs > 0)) throw new RangeError(`stepMs must be > 0, got ${this.stepMs}`);
    // `now` is still the previous check point while a check point is being evaluated.
    this.hitTest = (x0, y0, x1, y1, t) => this.colliders.hit(x0, y0, x1, y1, this.now, t);
    this.install(scene);
  }

  get scene(): Scene {
    return this.sceneNow;
  }

  /** tiles per second */
  get robotSpeed(): number {
    return this.speed;
  }

  /** The physics step, ms of sim time (a recording names it, so its replay steps alike). */
  get step(): number {
    return this.stepMs;
  }

  /** A world that goes on from `state` (World.restState() of a world of the same scene and options). */
  static fromRestState(scene: Scene, state: WorldRestState, options: WorldOptions = {}): World {
    const world = new World(scene, options);
    world.robot.place(state.x, state.y, state.facing);
    world.visited.markRows(state.visited);
    world.sonars.restore(state.sonars, world.robot.x, world.robot.y);
    world.now = state.t;
    return world;
  }

  /** The whole state of a world at rest (null while the robot moves, or with events not yet collected). */
  restState(): WorldRestState | null {
    if (this.robot.isMoving() || this.pending.length > 0) return null;
    return {
      t: this.now,
      x: this.robot.x,
      y: this.robot.y,
      facing: this.robot.facing,
      visited: this.visited.rowsAsStrings(),
      sonars: this.sonars.memory(),
    };
  }

  /**
   * The person lifting the robot onto its start pose: a running motion is halted (its answer still goes out,
   * so a client waiting for it is not left hanging), then the room starts over at sim time 0 with the same
   * scene: the robot on `scene.robot`, moving obstacles at the start of their paths, timed obstacles at time
   * 0, nothing visited but the start tile. The sonars then report what they see at the new pose.
   */
  carryBack(): void {
    this.reset(this.sceneNow);
  }

  /** Switch to another room: what a carry-back does, in `scene` (already validated). */
  loadScene(scene: Scene): void {
    this.reset(scene);
  }

  private reset(scene: Scene): void {
    if (this.robot.isMoving()) this.command({ kind: "halt" }, this.now);
    const halted = this.pending;
    const before = this.sonars.readouts();
    this.install(scene);
    // Every sonar that sees the robot now reports it (as when it comes to rest in a beam), and one that saw
    // it before and no longer does (or is gone with the old scene) says so: listeners know at once where the
    // robot is.
    const after = this.sonars.readouts();
    const sawIt = (name: string) => before.some((s) => s.name === name && s.distance !== null);
    const gone = before.filter((s) => s.distance !== null && !after.some((a) => a.name === s.name));
    const report = (s: SonarReadout, distance: number | null): SimEvent => ({
      type: "sonar",
      at: 0,
      name: s.name,
      distance,
      axis: s.axis,
    });
    this.pending = [
      ...halted,
      ...after.filter((s) => s.distance !== null || sawIt(s.name)).map((s) => report(s, s.distance)),
      ...gone.map((s) => report(s, null)),
    ];
  }

  /** A fresh room at sim time 0: the robot on the scene's start pose, nothing visited but its tile. */
  private install(scene: Scene): void {
    this.sceneNow = scene;
    this.robot = new RobotKinematics(scene.robot.col, scene.robot.row, scene.robot.facing, this.speed);
    this.colliders = new Colliders(scene);
    this.sonars = new SonarBank(scene.sonars, this.robot.x, this.robot.y);
    this.visited = new VisitedGrid(scene.room.cols, scene.room.rows);
    this.visited.markPoint(this.robot.x, this.robot.y);
    this.now = 0;
  }

  /** Give the robot a command at sim time `t` (>= time()); its events come with the next `advanceTo`. */
  command(cmd: WorldCommand, t: number): void {
    this.stepTo(t);
    const wasMoving = this.robot.isMoving();
    const events = this.robot.apply(cmd, t);
    this.evaluate(t, wasMoving, events); // a zero-length motion ends right here
  }

  /** Run the physics up to sim time `t` and return every event since the last call, in order. */
  advanceTo(t: number): SimEvent[] {
    this.stepTo(t);
    const out = this.pending;
    this.pending = [];
    return out;
  }

  time(): number {
    return this.now;
  }

  isMoving(): boolean {
    return this.robot.isMoving();
  }

  /** When the running motion ends by itself, or null (nothing running, or a move until collision). */
  motionEndsAt(): number | null {
    return this.robot.endsAt();
  }

  pose(): WorldPose {
    const { x, y, facing } = this.robot;
    return { x, y, heading: this.robot.heading(this.now), facing, col: Math.floor(x), row: Math.floor(y) };
  }

  sonarState(): SonarReadout[] {
    return this.sonars.readouts();
  }

  visitedGrid(): string[] {
    return this.visited.rowsAsStrings();
  }

  /** Names of the static obstacles that exist at the current sim time. */
  activeStatics(): string[] {
    return this.colliders.activeStatics(this.now);
  }

  hasMovingObstacles(): boolean {
    return this.colliders.tracks.length > 0;
  }

  snapshot(): SimSnapshot {
    const { x, y, heading } = this.pose();
    return {
      t: this.now,
      robot: { x, y, heading, moving: this.isMoving() },
      moving: this.colliders.movingBoxes(this.now),
      activeStatics: this.activeStatics(),
      sonars: this.sonars.readouts().map(({ name, distance }) => ({ name, distance })),
      visited: this.visited.rowsAsStrings(),
    };
  }

  private stepTo(t: number): void {
    if (!Number.isFinite(t) || t < this.now)
      throw new RangeError(`sim time must not go back: ${t} < ${this.now}`);
    while (this.now < t && this.robot.isMoving()) {
      let next = Math.min(t, (Math.floor(this.now / this.stepMs + 1e-9) + 1) * this.stepMs);
      const end = this.robot.endsAt();
      if (end !== null && end > this.now) next = Math.min(next, end);
      this.evaluate(next);
    }
    this.now = t;
  }

  /** One check point at sim time t: move or collide, finish motions, mark tiles, read the sonars. */
  private evaluate(t: number, wasMoving = this.robot.isMoving(), earlier: SimEvent[] = []): void {
    const x0 = this.robot.x;
    const y0 = this.robot.y;
    const terminal = [...earlier, ...this.robot.advance(t, this.hitTest)];
    const { x, y } = this.robot;
    this.visited.markSegment(x0, y0, x, y);
    // Sonar reports come before the moveDone / collision of the same instant, so a client that reacts to the
    // end of a move already knows what the sonars see at the final pose.
    const sonar = this.sonars.update(t, x, y, wasMoving && !this.robot.isMoving());
    this.pending.push(...sonar, ...terminal);
    this.now = t;
  }
}

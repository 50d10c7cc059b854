import type { Clock, Timer } from "../shared/clock.js";
import { silentLogger, type Logger } from "../shared/logger.js";
import type { Scene } from "../shared/scene.js";
import type { SimSnapshot } from "../shared/state.js";
import type { SimEvent, SimInput, WorldCommand } from "./simTypes.js";
import type { World } from "./World.js";

export interface SimRunnerOptions {
  world: World;
  clock: Clock;
  /** ms of clock time between ticks; default 50 (20 snapshots a second while anything moves) */
  tickMs?: number;
  logger?: Logger;
}

type Listener<T> = (value: T) => void;

/**
 * Drives a World from a Clock: sim time is the clock time elapsed since `start()` (a sped-up clock makes a
 * fast simulation; SIM_SPEED is the clock's business). Ticks every `tickMs`, plus one timeout at the exact
 * end of each commanded motion, so a move-done is never a tick late. Snapshots go out every tick while
 * anything moves (the robot, a moving obstacle, a static obstacle appearing or vanishing) and once more
 * when it all comes to rest; a snapshot is built only while someone listens to them (`onActiveTick` says
 * that such a tick happened, without one).
 */
export class SimRunner {
  private readonly worldRef: World;
  private readonly clock: Clock;
  private readonly tickMs: number;
  private readonly log: Logger;
  private readonly eventListeners = new Set<Listener<SimEvent>>();
  private readonly snapshotListeners = new Set<Listener<SimSnapshot>>();
  private readonly activeListeners = new Set<Listener<void>>();
  private readonly inputListeners = new Set<Listener<SimInput>>();
  private ticker: Timer | null = null;
  /** the timeouts at the exact ends of commanded motions */
  private readonly motionTimers = new Set<Timer>();
  /** clock time that corresponds to sim time 0; null while stopped */
  private origin: number | null = null;
  private wasActive = false;
  private lastStatics = "";
  private readonly outbox: Array<{ event: SimEvent } | { snapshot: SimSnapshot } | { active: true }> = [];
  private draining = false;

  constructor(options: SimRunnerOptions) {
    this.worldRef = options.world;
    this.clock = options.clock;
    this.tickMs = options.tickMs ?? 50;
    this.log = options.logger ?? silentLogger;
    if (!(this.tickMs > 0)) throw new RangeError(`tickMs must be > 0, got ${this.tickMs}`);
  }

  get world(): World {
    return this.worldRef;
  }

  /** The clock the sim time runs on, for timers that keep sim time (the 2018 dialect's sonar sampling). */
  get simClock(): Clock {
    return this.clock;
  }

  isRunning(): boolean {
    return this.origin !== null;
  }

  /** Sim time now (ms); the world's time while stopped. */
  simTime(): number {
    if (this.origin === null) return this.worldRef.time();
    return Math.max(this.worldRef.time(), this.clock.now() - this.origin);
  }

  /** Begin ticking. A restart continues the sim time where it stopped. */
  start(): void {
    if (this.origin !== null) return;
    this.origin = this.clock.now() - this.worldRef.time();
    this.lastStatics = this.worldRef.activeStatics().join("\n");
    this.wasActive = true; // so the first tick reports the initial state even in a still room
    this.ticker = this.clock.interval(this.tickMs, () => this.tick());
    this.log.debug({ tickMs: this.tickMs, t: this.worldRef.time() }, "sim runner started");
  }

  /** Cancel every timer; the world keeps its state. */
  stop(): void {
    this.ticker?.cancel();
    this.ticker = null;
    this.cancelMotionTimers();
    this.origin = null;
  }

  /**
   * Carry the robot back (World.carryBack): halted, on the scene's start pose, the room at sim time 0 again.
   * Works stopped or running; running, the sim clock starts over from now and the halt's answer, the sonar
   * reports and a snapshot go out before this returns.
   */
  carryBack(): void {
    this.tellInput({ type: "carryBack", t: this.simTime() });
    this.restart(() => this.worldRef.carryBack(), "robot carried back to the start");
  }

  /** Switch rooms without a restart: a carry-back into `scene` (validated by the caller). */
  loadScene(scene: Scene): void {
    this.tellInput({ type: "loadScene", t: this.simTime(), scene });
    this.restart(() => this.worldRef.loadScene(scene), "room switched");
  }

  private restart(reset: () => void, what: string): void {
    this.cancelMotionTimers();
    reset();
    this.log.info({ scene: this.worldRef.scene.name }, what);
    if (this.origin === null) return;
    this.origin = this.clock.now();
    this.wasActive = true; // the new pose goes out at once, even in a still room
    this.lastStatics = this.worldRef.activeStatics().join("\n");
    this.tick();
  }

  private cancelMotionTimers(): void {
    for (const timer of this.motionTimers) timer.cancel();
    this.motionTimers.clear();
  }

  /** Apply a command now; its immediate events (ignored, interrupted) are dispatched before this returns. */
  command(cmd: WorldCommand): void {
    if (this.origin === null) throw new Error("SimRunner.command: the runner is not started");
    const t = this.simTime();
    this.tellInput({ type: "command", t, cmd });
    this.worldRef.command(cmd, t);
    this.tick();
    const end = this.worldRef.motionEndsAt();
    if (end === null) return;
    const timer = this.clock.timeout(end - this.simTime(), () => {
      this.motionTimers.delete(timer);
      this.tick();
    });
    this.motionTimers.add(timer);
  }

  /** Listen to every World event; returns the function that unsubscribes. */
  onEvent(fn: Listener<SimEvent>): () => void {
    this.eventListeners.add(fn);
    return () => this.eventListeners.delete(fn);
  }

  /**
   * Listen to what goes into the World, told just before it is applied (the world still as it was): every
   * command, every time the World is brought forward, carry-backs and room switches. A recorder
   * (server/replay/SimTape.ts) keeps them; returns the function that unsubscribes.
   */
  onInput(fn: Listener<SimInput>): () => void {
    this.inputListeners.add(fn);
    return () => this.inputListeners.delete(fn);
  }

  /** Listen to snapshots for the 3D view; returns the function that unsubscribes. */
  onSnapshot(fn: Listener<SimSnapshot>): () => void {
    this.snapshotListeners.add(fn);
    return () => this.snapshotListeners.delete(fn);
  }

  /**
   * Be told of every tick a snapshot goes out in (something moved, or it all came to rest), in the same
   * place among the events, without the snapshot: for who only needs to know that the room may look
   * different now (the 2018 sonar sampler). A run with no viewer builds no snapshot at all (npm run
   * simulate: about 3,500 in the furnished 20×20 room). Returns the function that unsubscribes.
   */
  onActiveTick(fn: () => void): () => void {
    this.activeListeners.add(fn);
    return () => this.activeListeners.delete(fn);
  }

  private tick(): void {
    if (this.origin === null) return;
    const t = this.simTime();
    this.tellInput({ type: "advance", t });
    for (const e of this.worldRef.advanceTo(t)) this.outbox.push({ event: e });
    const statics = this.worldRef.activeStatics().join("\n");
    const active =
      this.worldRef.isMoving() || this.worldRef.hasMovingObstacles() || statics !== this.lastStatics;
    this.lastStatics = statics;
    if (active || this.wasActive) {
      if (this.snapshotListeners.size > 0) this.outbox.push({ snapshot: this.worldRef.snapshot() });
      if (this.activeListeners.size > 0) this.outbox.push({ active: true });
    }
    this.wasActive = active;
    this.drain();
  }

  /**
   * Deliver in order. A listener that commands the runner (a test client, the adapter in one process) makes
   * a nested tick; its output waits behind what is already queued instead of overtaking it.
   */
  private drain(): void {
    if (this.draining) return;
    this.draining = true;
    try {
      for (let item = this.outbox.shift(); item; item = this.outbox.shift()) {
        if ("event" in item) this.emit(this.eventListeners, item.event);
        else if ("snapshot" in item) this.emit(this.snapshotListeners, item.snapshot);
        else this.emit(this.activeListeners, undefined);
      }
    } finally {
      this.draining = false;
    }
  }

  private tellInput(input: SimInput): void {
    if (this.inputListeners.size > 0) this.emit(this.inputListeners, input);
  }

  /** One listener's error is logged and does not keep the others from hearing the event. */
  private emit<T>(listeners: Set<Listener<T>>, value: T): void {
    for (const fn of listeners) {
      try {
        fn(value);
      } catch (err) {
        this.log.error({ err }, "sim listener failed");
      }
    }
  }
}

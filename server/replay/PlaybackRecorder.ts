import type { Clock } from "../../shared/clock.js";
import type { Logger } from "../../shared/logger.js";
import {
  RUN_FILE_FORMAT,
  RUN_FILE_VERSION,
  type RunFile,
  type RunResult,
  type TimelineEntry,
} from "../../shared/runFile.js";
import type { Scene } from "../../shared/scene.js";
import type { RuntimeSettings } from "../../shared/settings.js";
import type { RobotState } from "../../shared/state.js";
import { FACINGS } from "../../shared/tiles.js";
import { staleCommand } from "../../shared/staleCommand.js";
import { topics } from "../../shared/topics.js";
import type { MqttBus } from "../mqtt/MqttBus.js";
import { UNBEGUN_START_MS, type RecordedRun } from "./RunRecorder.js";
import { runStateOf } from "./runStateOf.js";

export interface PlaybackRecorderOptions {
  robot: string;
  /** the robot's room (its tiles, for the player to draw the poses on) */
  scene: Scene;
  /** an MQTT connection of its own, started (subscriptions only) */
  bus: MqttBus;
  clock: Clock;
  /** the strategy when no settings were ever published */
  defaultStrategy: "default" | "seed";
  /** wall-clock ms (epoch), for the file's recordedAt and a command's age (shared/staleCommand.ts) */
  wallNow: () => number;
  sink: (file: RunFile, run: RecordedRun) => Promise<void>;
  logger: Logger;
}

interface OpenRun {
  startId: string;
  /** clock ms of its START */
  startT: number;
  recordedAt: number;
  settings: RuntimeSettings | null;
  startedAt: number | null;
  timeline: TimelineEntry[];
  moves: RunResult["moves"];
  bumps: number;
  last: RobotState | null;
}

const MOVE_KIND = { w: "forward", s: "backward", a: "turnLeft", d: "turnRight" } as const;

/**
 * Records every run of a physical robot (ROBOT=physical, docs/replay.md) as a "playback" run file: there is
 * no sim to tape, so the file holds what the robot reported, as the cleaner took it (the pose it tracks from
 * the robot's move answers, each collision the robot reported) and the run's START/STOP and answers, from the
 * START the cleaner accepted to its done, stopped or idle state. It can be played back, never re-simulated.
 */
export class PlaybackRecorder {
  private settings: RuntimeSettings | null = null;
  private run: OpenRun | null = null;
  private readonly writes = new Set<Promise<void>>();

  constructor(private readonly opts: PlaybackRecorderOptions) {}

  async start(): Promise<void> {
    const { bus, robot } = this.opts;
    await bus.subscribe(topics.settings(robot), (s) => (this.settings = s));
    await bus.subscribe(topics.cmd(robot), (cmd) => {
      // the cleaner refuses a command that came too late (shared/staleCommand.ts): not on the timeline either
      if (!staleCommand(cmd.ts, this.opts.wallNow())) this.onCmd(cmd.cmd, cmd.id, cmd.user);
    });
    await bus.subscribe(topics.cmdReply(robot), (r) => this.onReply(r.id, r.ok, r.reason ?? null));
    await bus.subscribe(topics.state(robot), (s) => this.onState(s));
    await bus.subscribe(topics.move(robot), (m) => {
      if (!this.run || m.move === "h") return;
      this.run.moves[MOVE_KIND[m.move]]++;
      this.run.moves.total++;
    });
    await bus.subscribe(topics.event(robot), (e) => {
      if (!this.run || e.type !== "collision") return;
      this.run.bumps++;
      this.note({ type: "bump", t: this.now(), object: e.object });
    });
  }

  /** run files being written (an InFlightCounter probe) */
  get pending(): number {
    return this.writes.size;
  }

  async stop(): Promise<void> {
    while (this.writes.size > 0) await Promise.all([...this.writes]);
  }

  private now(): number {
    return Math.max(0, this.opts.clock.now());
  }

  private note(entry: TimelineEntry): void {
    this.run?.timeline.push(entry);
  }

  private onCmd(cmd: "start" | "stop", id: string, user: string): void {
    const t = this.now();
    const stale = this.run;
    // a START its cleaner never began (no answer: down, restarting) is let go, as RunRecorder does: the next
    // run's file would begin at it, hours of nothing to play before this run
    if (cmd === "start" && stale?.startedAt === null && t - stale.startT >= UNBEGUN_START_MS) {
      this.opts.logger.warn(
        { robot: this.opts.robot, start: stale.startId },
        "a START never began: not recorded",
      );
      this.run = null;
    }
    if (!this.run && cmd === "start") {
      const moves = { forward: 0, backward: 0, turnLeft: 0, turnRight: 0, total: 0 };
      const recordedAt = this.opts.wallNow();
      this.run = {
        startId: id,
        startT: t,
        recordedAt,
        settings: this.settings,
        startedAt: null,
        timeline: [],
        moves,
        bumps: 0,
        last: null,
      };
    }
    this.note({ type: cmd, t, user });
  }

  private onReply(id: string, ok: boolean, reason: string | null): void {
    const run = this.run;
    if (!run || run.startId !== id) return;
    this.note({ type: "reply", t: this.now(), ok, reason });
    if (!ok && run.startedAt === null) this.run = null; // a refused START is no run
  }

  private onState(s: RobotState): void {
    const run = this.run;
    if (!run) return;
    const at = runStateOf(run, s);
    if (at === "before") return;
    if (at === "other") return this.finish(run, "interrupted", s.message);
    const before = run.last?.pose;
    if (!before || before.col !== s.pose.col || before.row !== s.pose.row || before.facing !== s.pose.facing)
      this.note({ type: "pose", t: this.now(), ...poseOf(s.pose) });
    run.last = s;
    if (at !== "on") this.finish(run, at, s.reason ?? (at === "interrupted" ? s.message : null));
  }

  private finish(run: OpenRun, outcome: RunResult["outcome"], reason: string | null): void {
    this.run = null;
    const { robot, scene } = this.opts;
    const runStarted = run.startedAt;
    const last = run.last;
    if (runStarted === null || !last) return;
    const startT = run.timeline.find((e) => e.type === "start")?.t ?? 0;
    const file: RunFile = {
      format: RUN_FILE_FORMAT,
      version: RUN_FILE_VERSION,
      kind: "playback",
      robot,
      recordedAt: run.recordedAt,
      strategy: run.settings?.strategy ?? this.opts.defaultStrategy,
      settings: run.settings,
      scene,
      savedMap: null,
      world: null,
      timeline: run.timeline,
      result: {
        outcome,
        reason: reason?.slice(0, 500) ?? null,
        startT,
        endT: this.now(),
        moves: run.moves,
        bumps: run.bumps,
        visitedGrid: [],
        finalPose: { ...poseOf(last.pose), facing: last.pose.facing },
      },
    };
    const write = this.opts
      .sink(file, { robot, runStarted })
      .catch((err: unknown) =>
        this.opts.logger.error({ robot, err: (err as Error).message }, "the run's recording was not saved"),
      );
    this.writes.add(write);
    void write.finally(() => this.writes.delete(write));
  }
}

/** The tracked tile pose as the run file's pose: the tile's centre (tile units), heading in degrees from north. */
function poseOf(p: RobotState["pose"]): { x: number; y: number; heading: number } {
  return { x: p.col + 0.5, y: p.row + 0.5, heading: FACINGS.indexOf(p.facing) * 90 };
}

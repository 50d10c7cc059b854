import { readFile } from "node:fs/promises";
import path from "node:path";
import type { Logger } from "../../shared/logger.js";
import {
  RUN_FILE_FORMAT,
  RUN_FILE_VERSION,
  type RunFile,
  type RunResult,
  type TimelineEntry,
} from "../../shared/runFile.js";
import { SavedMapSchema, type SavedMap } from "../../shared/savedMap.js";
import type { RuntimeSettings } from "../../shared/settings.js";
import type { RobotState } from "../../shared/state.js";
import { staleCommand } from "../../shared/staleCommand.js";
import { topics } from "../../shared/topics.js";
import type { SimRunner } from "../../sim/SimRunner.js";
import type { MqttBus } from "../mqtt/MqttBus.js";
import { runStateOf } from "./runStateOf.js";
import { SimTape } from "./SimTape.js";

/** Which run a recording is of: the robot and its cleaner's `startedAt` (the history row's run_started). */
export interface RecordedRun {
  robot: string;
  runStarted: number;
}

export interface RunRecorderOptions {
  robot: string;
  runner: SimRunner;
  /** an MQTT connection of its own, started (subscriptions only) */
  bus: MqttBus;
  /** MAPS_DIR: where the cleaner's saved map is read at START */
  mapsDir: string;
  /** the strategy and map use when no settings were ever published */
  defaults: { strategy: "default" | "seed"; useMap: boolean };
  /** wall-clock ms (epoch), for the file's recordedAt and a command's age (shared/staleCommand.ts) */
  wallNow: () => number;
  /** where a finished run's file goes (RecordingStore.save, or a CLI's file) */
  sink: (file: RunFile, run: RecordedRun) => Promise<void>;
  logger: Logger;
}

/**
 * A START its cleaner has not begun (no cleaning state) this long after it, sim ms, is let go: the cleaner
 * never got it or never answered (down, restarting: the console said 504 long ago). Until then the tape
 * holds, keeping every reading, and a later START would be recorded from this one. The cleaner answers at
 * once, so this is far beyond any stall.
 */
export const UNBEGUN_START_MS = 10 * 60_000;

interface OpenRun {
  startT: number;
  /** sim time the wait for the run's beginning is counted from (a carry-back sets sim time back) */
  waitFrom: number;
  startedAt: number | null;
  recordedAt: number;
  settings: RuntimeSettings | null;
  savedMap: Promise<SavedMap | null>;
  startId: string;
  lastMap: string[] | null;
  lastKey: string;
  last: RobotState | null;
}

/**
 * Records every run of one simulated robot (issue 12): a SimTape on the robot's SimRunner for the world,
 * the robot's MQTT topics for what the cleaner was told and believed. A run is recorded from the START the
 * cleaner accepted to its done, stopped (or idle: interrupted) state; a refused START records nothing.
 */
export class RunRecorder {
  private readonly tape: SimTape;
  private settings: RuntimeSettings | null = null;
  private run: OpenRun | null = null;
  private readonly writes = new Set<Promise<void>>();
  /** map reads under way (a START's saved map) */
  private reading = 0;

  constructor(private readonly opts: RunRecorderOptions) {
    this.tape = new SimTape(opts.runner);
  }

  async start(): Promise<void> {
    const { bus, robot } = this.opts;
    this.tape.start();
    await bus.subscribe(topics.settings(robot), (s) => (this.settings = s));
    await bus.subscribe(topics.cmd(robot), (cmd) => {
      // the cleaner refuses a command that came too late and never tells its session: nor does the tape
      if (!staleCommand(cmd.ts, this.opts.wallNow())) this.onCmd(cmd.cmd, cmd.id, cmd.user);
    });
    await bus.subscribe(topics.cmdReply(robot), (r) => this.onReply(r.id, r.ok, r.reason ?? null));
    await bus.subscribe(topics.state(robot), (s) => this.onState(s));
    await bus.subscribe(topics.sensor("thermometer"), (r) =>
      this.noteReading({ type: "sensor", t: this.tape.now(), origin: "thermometer", value: r.value }),
    );
    await bus.subscribe(topics.sensor("clock"), (r) =>
      this.noteReading({ type: "sensor", t: this.tape.now(), origin: "clock", value: r.value }),
    );
  }

  /** Stop listening; a file still being written is awaited. */
  async stop(): Promise<void> {
    this.tape.stop();
    await this.flush();
  }

  /**
   * File work under way (a saved map being read, a run's file being written): an InFlightCounter probe, so virtual
   * time waits for it and a quiet system has no file operation left open.
   */
  get pending(): number {
    return this.writes.size + this.reading;
  }

  /** Wait until every finished run's file is with the sink. */
  async flush(): Promise<void> {
    while (this.writes.size > 0) await Promise.all([...this.writes]);
  }

  private onCmd(cmd: "start" | "stop", id: string, user: string): void {
    const t = this.tape.now();
    if (cmd === "stop") return this.tape.note({ type: "stop", t, user });
    this.dropUnbegun();
    if (this.run) return this.tape.note({ type: "start", t, user });
    if (!this.tape.hold()) {
      this.opts.logger.warn({ robot: this.opts.robot }, "START while the sim never rested: not recorded");
      return;
    }
    const settings = this.settings;
    this.run = {
      startT: t,
      waitFrom: t,
      startedAt: null,
      recordedAt: this.opts.wallNow(),
      settings,
      savedMap: (settings?.useMap ?? this.opts.defaults.useMap) ? this.readMap() : Promise.resolve(null),
      startId: id,
      lastMap: null,
      lastKey: "",
      last: null,
    };
    this.tape.note({ type: "start", t, user });
  }

  private onReply(id: string, ok: boolean, reason: string | null): void {
    const run = this.run;
    if (!run || run.startId !== id) return;
    this.tape.note({ type: "reply", t: this.tape.now(), ok, reason });
    // A refused START is no run (no history row either): the tape moves on.
    if (!ok && run.startedAt === null) {
      this.run = null;
      this.tape.release();
    }
  }

  private onState(s: RobotState): void {
    const run = this.run;
    if (!run) return;
    const at = runStateOf(run, s);
    if (at === "before") return;
    if (at === "other") return this.finish(run, s, "interrupted");
    run.last = s;
    this.noteCleaner(run, s);
    if (at !== "on") this.finish(run, s, at);
  }

  /** Readings come every second or so: each is also the moment to let go of a START that never began. */
  private noteReading(entry: TimelineEntry): void {
    this.dropUnbegun();
    this.tape.note(entry);
  }

  private dropUnbegun(): void {
    const run = this.run;
    if (!run || run.startedAt !== null) return;
    const t = this.tape.now();
    if (t < run.waitFrom) run.waitFrom = t;
    if (t - run.waitFrom < UNBEGUN_START_MS) return;
    this.opts.logger.warn(
      { robot: this.opts.robot, start: run.startId },
      "a START never began (its cleaner did not answer): not recorded",
    );
    this.run = null;
    this.tape.release();
  }

  /** End the run being recorded now, as `outcome` (a simulation that hit its sim-time cap: unfinished). */
  endOpenRun(outcome: RunResult["outcome"], reason: string): void {
    const run = this.run;
    if (!run?.last) return;
    this.finish(run, { ...run.last, reason: null, message: reason }, outcome, reason);
  }

  /** The cleaner's belief, when it changed: the tiles that changed since the last entry. */
  private noteCleaner(run: OpenRun, s: RobotState): void {
    const cells: Array<[number, number, string]> = [];
    s.map.forEach((line, r) => {
      const before = run.lastMap?.[r];
      for (let c = 0; c < line.length; c++)
        if (before?.[c] !== line[c]) cells.push([r, c, line[c] as string]);
    });
    const key = `${s.phase}|${s.progress}|${s.pose.col},${s.pose.row},${s.pose.facing}`;
    if (cells.length === 0 && key === run.lastKey) return;
    run.lastMap = s.map;
    run.lastKey = key;
    this.tape.note({
      type: "cleaner",
      t: this.tape.now(),
      phase: s.phase,
      progress: s.progress,
      pose: s.pose,
      cells,
    });
  }

  private finish(
    run: OpenRun,
    s: RobotState,
    outcome: RunResult["outcome"],
    reason: string | null = s.reason ?? (outcome === "interrupted" ? s.message : null),
  ): void {
    this.run = null;
    const cut = this.tape.cut();
    this.tape.release();
    if (!cut || run.startedAt === null) return;
    const runStarted = run.startedAt;
    const { robot } = this.opts;
    const write = (async () => {
      const file: RunFile = {
        format: RUN_FILE_FORMAT,
        version: RUN_FILE_VERSION,
        kind: "simulated",
        robot,
        recordedAt: run.recordedAt,
        strategy: run.settings?.strategy ?? this.opts.defaults.strategy,
        settings: run.settings,
        scene: cut.scene,
        savedMap: await run.savedMap,
        world: cut.world,
        timeline: cut.timeline,
        result: {
          outcome,
          reason,
          startT: run.startT,
          endT: this.tape.now(),
          ...figures(cut.timeline),
          visitedGrid: cut.visitedGrid,
          finalPose: cut.finalPose,
        },
      };
      await this.opts.sink(file, { robot, runStarted });
    })().catch((err: unknown) =>
      this.opts.logger.error({ robot, err: (err as Error).message }, "the run's recording was not saved"),
    );
    this.writes.add(write);
    void write.finally(() => this.writes.delete(write));
  }

  private async readMap(): Promise<SavedMap | null> {
    const file = path.resolve(this.opts.mapsDir, `${this.opts.runner.world.scene.name}.json`);
    this.reading++;
    try {
      const parsed = SavedMapSchema.safeParse(JSON.parse(await readFile(file, "utf8")));
      return parsed.success ? parsed.data : null;
    } catch {
      return null; // no map yet (or an unreadable one, which the cleaner treats as none too)
    } finally {
      this.reading--;
    }
  }
}

/**
 * Moves (commands other than halt) and bumps (collisions) of the run: from its (first) START entry on, or
 * all of them when the timeline has none. By position, not time: a carry-back starts sim time over.
 */
export function figures(timeline: readonly TimelineEntry[]): Pick<RunResult, "moves" | "bumps"> {
  const moves = { forward: 0, backward: 0, turnLeft: 0, turnRight: 0, total: 0 };
  let bumps = 0;
  const from = Math.max(
    0,
    timeline.findIndex((e) => e.type === "start"),
  );
  for (const e of timeline.slice(from)) {
    if (e.type === "command" && e.cmd.kind !== "halt") {
      moves[e.cmd.kind]++;
      moves.total++;
    }
    if (e.type === "event" && e.event.type === "collision") bumps++;
  }
  return { moves, bumps };
}

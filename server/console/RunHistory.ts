import type { RunOutcome, RunRecord, RunSource } from "../../shared/api.js";
import type { Logger } from "../../shared/logger.js";
import type { StopReason } from "../../shared/messages.js";
import type { RobotState } from "../../shared/state.js";
import type { Db } from "./ConsoleDatabase.js";
import { stateToRunStep, type OpenRun } from "./stateToRunStep.js";

interface Row {
  id: number;
  robot: string;
  room: string;
  user: string | null;
  run_started: number;
  started_at: number;
  ended_at: number | null;
  outcome: RunOutcome;
  reason: StopReason | null;
  message: string | null;
  coverage: number;
  duration_ms: number | null;
  moves: number;
  bumps: number;
  recording: string | null;
  source: RunSource;
}

/** A finished run to add as it is (an imported run file, a simulated comparison). */
export interface FinishedRun {
  robot: string;
  room: string;
  user: string | null;
  source: Exclude<RunSource, "robot">;
  outcome: Exclude<RunOutcome, "running">;
  reason: StopReason | null;
  message: string | null;
  coverage: number;
  durationMs: number | null;
  moves: number;
  bumps: number;
}

/**
 * The run history in SQLite, recorded from the state stream the console receives anyway (see stateToRunStep).
 * A run's row is written when it begins and when it ends; in between only the memory copy follows its
 * progress, so an interrupted run keeps the last figures the console saw.
 */
export class RunHistory {
  private readonly open = new Map<string, OpenRun & { last: RobotState | null }>();

  constructor(
    private readonly db: Db,
    /** wall-clock ms (epoch): when people see a run begin and end */
    private readonly now: () => number,
    private readonly logger: Logger,
    /** whether the recording of that name is kept (RecordingStore); default: none is */
    private readonly hasRecording: (name: string) => boolean = () => false,
    /** the name a robot's run's recording gets (RecordingStore.nameOf) */
    private readonly recordingName: (robot: string, runStarted: number) => string | null = () => null,
  ) {
    const rows = db
      .prepare("SELECT id, robot, run_started FROM runs WHERE outcome = 'running'")
      .all() as Row[];
    for (const r of rows) this.open.set(r.robot, { id: r.id, runStarted: r.run_started, last: null });
  }

  observe(state: RobotState): void {
    const open = this.open.get(state.robot) ?? null;
    const step = stateToRunStep(open, state);
    switch (step.type) {
      case "none":
        return;
      case "progress":
        this.open.set(state.robot, { ...step.run, last: state });
        return;
      case "begin": {
        if (step.interrupted)
          this.close(state.robot, "interrupted", null, "a new run began before this one's end was seen");
        const id = this.insert(state);
        this.open.set(state.robot, { id, runStarted: state.startedAt ?? 0, last: state });
        this.logger.info({ robot: state.robot, run: id, user: state.user }, "run began");
        return;
      }
      case "end":
        if (step.outcome !== "interrupted") this.close(state.robot, step.outcome, state);
        // A cleaner that comes back idle from a crash says what happened (RunJournal); else it is a guess.
        else this.close(state.robot, "interrupted", null, interruptionNote(state));
        return;
    }
  }

  /** newest first */
  list(opts: { robot?: string; limit?: number } = {}): RunRecord[] {
    const limit = Math.min(Math.max(opts.limit ?? 50, 1), 500);
    const rows = (
      opts.robot
        ? this.db
            .prepare("SELECT * FROM runs WHERE robot = ? ORDER BY id DESC LIMIT ?")
            .all(opts.robot, limit)
        : this.db.prepare("SELECT * FROM runs ORDER BY id DESC LIMIT ?").all(limit)
    ) as Row[];
    return rows.map((r) => this.toRecord(r));
  }

  /** One run, with the name of its recording file (null when it has none). */
  get(id: number): { run: RunRecord; recording: string | null } | null {
    const row = this.db.prepare("SELECT * FROM runs WHERE id = ?").get(id) as Row | undefined;
    return row ? { run: this.toRecord(row), recording: row.recording } : null;
  }

  /**
   * Add a run that is over already, or (outcome running) one whose figures `finishRun` gives later; its
   * recording is `{source}-{id}.json`. Returns the row's id and that name.
   */
  addRun(run: FinishedRun | (Omit<FinishedRun, "outcome"> & { outcome: "running" })): {
    id: number;
    recording: string;
  } {
    const at = this.now();
    const result = this.db
      .prepare(
        `INSERT INTO runs (robot, room, user, run_started, started_at, ended_at, outcome, reason, message,
           coverage, duration_ms, moves, bumps, source)
         VALUES (?, ?, ?, 0, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)`,
      )
      .run(
        run.robot,
        run.room,
        run.user,
        at,
        run.outcome === "running" ? null : at,
        ...ending(run),
        run.source,
      );
    const id = Number(result.lastInsertRowid);
    const recording = `${run.source}-${id}.json`;
    this.db.prepare("UPDATE runs SET recording = ? WHERE id = ?").run(recording, id);
    return { id, recording };
  }

  /** The end of a run added as running (addRun). */
  finishRun(id: number, run: FinishedRun): void {
    this.db
      .prepare(
        `UPDATE runs SET ended_at = ?, outcome = ?, reason = ?, message = ?, coverage = ?, duration_ms = ?,
           moves = ?, bumps = ? WHERE id = ? AND outcome = 'running'`,
      )
      .run(this.now(), ...ending(run), id);
  }

  private toRecord(r: Row): RunRecord {
    return {
      id: r.id,
      robot: r.robot,
      room: r.room,
      user: r.user,
      startedAt: r.started_at,
      endedAt: r.ended_at,
      outcome: r.outcome,
      reason: r.reason,
      message: r.message,
      coverage: r.coverage,
      durationMs: r.duration_ms,
      moves: r.moves,
      bumps: r.bumps,
      source: r.source,
      recorded: r.recording !== null && this.hasRecording(r.recording),
    };
  }

  private insert(s: RobotState): number {
    const result = this.db
      .prepare(
        `INSERT INTO runs (robot, room, user, run_started, started_at, outcome, coverage, moves, bumps, recording)
         VALUES (?, ?, ?, ?, ?, 'running', ?, ?, ?, ?)`,
      )
      .run(
        s.robot,
        s.room,
        s.user,
        s.startedAt ?? 0,
        this.now(),
        s.progress,
        s.moves,
        s.bumps,
        s.startedAt === null ? null : this.recordingName(s.robot, s.startedAt),
      );
    return Number(result.lastInsertRowid);
  }

  /**
   * `final` is the state that ended the run; null when its end was not seen (the last one seen is used,
   * and `note` says why the run counts as interrupted).
   */
  private close(
    robot: string,
    outcome: Exclude<RunOutcome, "running">,
    final: RobotState | null,
    note: string | null = null,
  ): void {
    const run = this.open.get(robot);
    if (!run) return;
    this.open.delete(robot);
    const s = final ?? run.last;
    const end = final ? final.endedAt : (s?.ts ?? null);
    const duration = s && s.startedAt !== null && end !== null ? Math.max(0, end - s.startedAt) : null;
    this.db
      .prepare(
        `UPDATE runs SET ended_at = ?, outcome = ?, reason = ?, message = ?, duration_ms = ?,
           coverage = coalesce(?, coverage), moves = coalesce(?, moves), bumps = coalesce(?, bumps)
         WHERE id = ?`,
      )
      .run(
        this.now(),
        outcome,
        final?.reason ?? null,
        final ? final.message : note,
        duration,
        s?.progress ?? null,
        s?.moves ?? null,
        s?.bumps ?? null,
        run.id,
      );
    this.logger.info({ robot, run: run.id, outcome }, "run ended");
  }
}

/** The figures of a run's end, in the order of the columns outcome … bumps. */
function ending(run: Omit<FinishedRun, "outcome"> & { outcome: RunOutcome }) {
  return [run.outcome, run.reason, run.message, run.coverage, run.durationMs, run.moves, run.bumps] as const;
}

/** Why a run whose end the console never saw is over, from the state that showed it. */
function interruptionNote(state: RobotState): string {
  if (state.phase === "idle" && state.message) return state.message;
  return state.phase === "idle"
    ? "the cleaner came back idle: it restarted mid-run"
    : "the console missed the end of this run";
}

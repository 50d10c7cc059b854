import type { RunFile, TimelineEntry } from "../../../../shared/runFile.js";
import { parseScene, type Scene } from "../../../../shared/scene.js";
import type { SimSnapshot } from "../../../../shared/state.js";
import { replayRun, type Divergence } from "../../../../sim/RunReplayer.js";
import { shortestTurn } from "../../room/SnapshotInterpolator.js";

/** What the timeline can jump to: the moments a person wants to look at. */
export type MarkKind = "start" | "bump" | "obstacle" | "recheck" | "carryBack" | "stop" | "end";

export interface Mark {
  /** play time: ms of sim time since START */
  at: number;
  kind: MarkKind;
  text: string;
}

/** What the cleaner believed from `at` on (its `cleaner` entries, the map made whole). */
export interface Belief {
  at: number;
  phase: "idle" | "cleaning" | "returning" | "stopped" | "done";
  progress: number;
  pose: { col: number; row: number; facing: "n" | "e" | "s" | "w" };
  map: string[];
}

interface Frame {
  at: number;
  snapshot: SimSnapshot;
}

/**
 * One recorded run laid out on a play-time axis (ms of sim time since its START), ready to be shown at any
 * instant: the room's ground truth (snapshots), what the cleaner believed, and the marks to jump to. A
 * simulated run is re-simulated here (sim/RunReplayer.ts, the same code the server's verify runs) and checked
 * against its recording; a physical robot's run is laid out from the poses it reported, never re-simulated.
 * Pure: no DOM, no clock; the player asks for an instant and draws what it gets.
 *
 * A carry-back starts the room's sim time over at 0; the play time goes on (the time before it is added).
 */
export class ReplayTimeline {
  private readonly frames: Frame[] = [];
  private readonly beliefs: Belief[] = [];
  private readonly moveTimes: number[] = [];
  private readonly bumpTimes: number[] = [];
  readonly marks: Mark[] = [];
  /** ms of play time from START to the end of the run */
  readonly duration: number;
  /** where the re-simulation first differs from the recording (null: it gives the recorded run) */
  readonly divergence: Divergence | null;
  /** the divergence's moment on the play-time axis (null when none) */
  readonly divergenceAt: number | null;
  readonly kind: RunFile["kind"];
  /** the room, every default filled in */
  readonly scene: Scene;

  constructor(readonly file: RunFile) {
    this.kind = file.kind;
    this.scene = parseScene(file.scene, "scene");
    const startIndex = Math.max(
      0,
      file.timeline.findIndex((e) => e.type === "start"),
    );
    // play time of each entry: its sim time, carry-backs added up, minus START's
    let offset = 0;
    const playTimes = file.timeline.map((e) => {
      const at = offset + e.t;
      if (e.type === "carryBack") offset += e.t;
      return at;
    });
    const origin = playTimes[startIndex] ?? file.world?.base.t ?? 0;
    const play = (i: number) => Math.max(0, (playTimes[i] ?? origin) - origin);
    this.duration = Math.max(0, offset + file.result.endT - origin, ...playTimes.map((_, i) => play(i)));

    if (file.kind === "simulated") {
      let index = 0;
      const report = replayRun(file, (entry, world) => {
        const i = index++;
        if (entry.type === "command" || entry.type === "advance" || entry.type === "carryBack")
          this.addFrame(play(i), world.snapshot());
      });
      this.divergence = report.divergence;
    } else {
      this.divergence = null;
      file.timeline.forEach((e, i) => {
        if (e.type === "pose") this.addFrame(play(i), this.poseSnapshot(e));
      });
    }
    this.divergenceAt = this.divergence
      ? this.playTimeOf(this.divergence.simTimeMs, playTimes, origin)
      : null;
    this.collect(file.timeline, startIndex, play);
  }

  /** The room at play time t: the robot's pose between the two frames around t, blended. */
  snapshotAt(t: number): SimSnapshot | null {
    const i = lastAtOrBefore(this.frames, t);
    const before = this.frames[Math.max(0, i)];
    if (!before) return null;
    const after = this.frames[i + 1];
    if (i < 0 || !after || after.at <= before.at) return before.snapshot;
    const f = Math.min(1, Math.max(0, (t - before.at) / (after.at - before.at)));
    const a = before.snapshot.robot;
    const b = after.snapshot.robot;
    const lerp = (p: number, q: number) => p + (q - p) * f;
    const next = new Map(after.snapshot.moving.map((m) => [m.name, m]));
    return {
      ...before.snapshot,
      t: lerp(before.snapshot.t, after.snapshot.t),
      robot: {
        x: lerp(a.x, b.x),
        y: lerp(a.y, b.y),
        heading: (((a.heading + shortestTurn(a.heading, b.heading) * f) % 360) + 360) % 360,
        moving: a.moving,
      },
      moving: before.snapshot.moving.map((m) => {
        const n = next.get(m.name) ?? m;
        return { ...m, x: lerp(m.x, n.x), y: lerp(m.y, n.y) };
      }),
    };
  }

  /** Where the robot went from START to play time t: the trail a seek draws at once. */
  trailUntil(t: number): Array<{ x: number; y: number }> {
    const end = lastAtOrBefore(this.frames, t);
    const points = this.frames
      .slice(0, end + 1)
      .map((f) => ({ x: f.snapshot.robot.x, y: f.snapshot.robot.y }));
    const now = this.snapshotAt(t);
    if (now) points.push({ x: now.robot.x, y: now.robot.y });
    return points;
  }

  /** What the cleaner believed at play time t (its first belief before it said anything). */
  beliefAt(t: number): Belief | null {
    const i = lastAtOrBefore(this.beliefs, t);
    return this.beliefs[Math.max(0, i)] ?? null;
  }

  /** Moves sent and bumps met from START to play time t. */
  figuresAt(t: number): { moves: number; bumps: number } {
    return { moves: countAtOrBefore(this.moveTimes, t), bumps: countAtOrBefore(this.bumpTimes, t) };
  }

  /** The first mark after t (of one of `kinds`, default any), or null. */
  nextMark(t: number, kinds?: readonly MarkKind[]): Mark | null {
    return this.marks.find((m) => m.at > t + 0.5 && (!kinds || kinds.includes(m.kind))) ?? null;
  }

  /** The last mark before t (of one of `kinds`), or null. */
  previousMark(t: number, kinds?: readonly MarkKind[]): Mark | null {
    for (let i = this.marks.length - 1; i >= 0; i--) {
      const m = this.marks[i] as Mark;
      if (m.at < t - 0.5 && (!kinds || kinds.includes(m.kind))) return m;
    }
    return null;
  }

  /** How many marks happened at or before t: the event log shows these. */
  marksUntil(t: number): number {
    return countAtOrBefore(
      this.marks.map((m) => m.at),
      t,
    );
  }

  private addFrame(at: number, snapshot: SimSnapshot): void {
    const last = this.frames[this.frames.length - 1];
    // Rows that did not change are shared with the frame before: a long run stays small in memory.
    if (last && sameRows(last.snapshot.visited, snapshot.visited)) snapshot.visited = last.snapshot.visited;
    if (last && last.at === at) last.snapshot = snapshot;
    else this.frames.push({ at, snapshot });
  }

  private poseSnapshot(e: Extract<TimelineEntry, { type: "pose" }>): SimSnapshot {
    return {
      t: e.t,
      robot: { x: e.x, y: e.y, heading: e.heading, moving: false },
      moving: [],
      activeStatics: this.scene.staticObstacles.map((o) => o.name),
      sonars: [],
      visited: [],
    };
  }

  private playTimeOf(simTimeMs: number, playTimes: readonly number[], origin: number): number {
    // the first entry at or after the divergence's sim time (a carry-back resets sim time: search in order)
    const i = this.file.timeline.findIndex((e) => e.t >= simTimeMs);
    return Math.max(0, (i < 0 ? origin + this.duration : (playTimes[i] as number)) - origin);
  }

  /** Beliefs, moves, bumps and marks from the timeline. */
  private collect(timeline: readonly TimelineEntry[], startIndex: number, play: (i: number) => number): void {
    const { cols, rows } = this.scene.room;
    let map = Array.from({ length: rows }, () => "0".repeat(cols));
    const scenePose = this.scene.robot;
    this.beliefs.push({
      at: 0,
      phase: "idle",
      progress: 0,
      pose: { col: scenePose.col, row: scenePose.row, facing: scenePose.facing },
      map,
    });
    timeline.forEach((e, i) => {
      const at = play(i);
      const counts = i >= startIndex;
      switch (e.type) {
        case "command":
          if (counts && e.cmd.kind !== "halt") this.moveTimes.push(at);
          return;
        case "event":
          if (counts && e.event.type === "collision") {
            this.bumpTimes.push(at);
            this.mark(at, "bump", `bump into ${e.event.objectName}`);
          }
          return;
        case "bump":
          if (counts) {
            this.bumpTimes.push(at);
            this.mark(at, "bump", `bump into ${e.object}`);
          }
          return;
        case "cleaner": {
          const next = map.slice();
          for (const [r, c, s] of e.cells) {
            const line = next[r];
            if (line === undefined || c >= line.length) continue;
            const was = line[c];
            next[r] = line.slice(0, c) + s + line.slice(c + 1);
            if (!counts) continue;
            if (s === "x" && was !== "x")
              this.mark(at, "obstacle", `obstacle learnt at column ${c}, row ${r}`);
            if ((was === "t" || was === "p") && s !== "t" && s !== "p")
              this.mark(
                at,
                "recheck",
                `re-checked column ${c}, row ${r}: ${s === "x" ? "obstacle" : "free"}`,
              );
          }
          map = next;
          const belief = { at, phase: e.phase, progress: e.progress, pose: e.pose, map };
          const last = this.beliefs[this.beliefs.length - 1] as Belief;
          if (last.at === at) this.beliefs[this.beliefs.length - 1] = belief;
          else this.beliefs.push(belief);
          return;
        }
        case "start":
          this.mark(at, "start", i === startIndex ? `START by ${e.user ?? "?"}` : "START again");
          return;
        case "stop":
          this.mark(at, "stop", `STOP by ${e.user ?? "?"}`);
          return;
        case "carryBack":
          if (counts) this.mark(at, "carryBack", "carried back to the start tile");
          return;
        case "advance":
        case "reply":
        case "sensor":
        case "pose":
          return;
      }
    });
    const r = this.file.result;
    this.mark(this.duration, "end", `ended: ${r.outcome}${r.reason ? ` (${r.reason})` : ""}`);
    this.marks.sort((a, b) => a.at - b.at);
  }

  private mark(at: number, kind: MarkKind, text: string): void {
    this.marks.push({ at, kind, text });
  }
}

/** Index of the last item with `at` <= t (-1 when none); items sorted by `at`. */
function lastAtOrBefore(items: ReadonlyArray<{ at: number }>, t: number): number {
  let lo = 0;
  let hi = items.length;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if ((items[mid] as { at: number }).at <= t) lo = mid + 1;
    else hi = mid;
  }
  return lo - 1;
}

function countAtOrBefore(times: readonly number[], t: number): number {
  let lo = 0;
  let hi = times.length;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if ((times[mid] as number) <= t) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}

function sameRows(a: readonly string[], b: readonly string[]): boolean {
  return a.length === b.length && a.every((row, i) => row === b[i]);
}

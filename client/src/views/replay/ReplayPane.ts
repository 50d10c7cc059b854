import type { RobotState } from "../../../../shared/state.js";
import { h } from "../../dom.js";
import { formatDateTime, percent } from "../../format.js";
import { RoomView } from "../../room/RoomView.js";
import { TileMap2D } from "../TileMap2D.js";
import { describeDivergence } from "./describeDivergence.js";
import { formatPlayTime } from "./formatPlayTime.js";
import type { ReplayTimeline } from "./ReplayTimeline.js";
import type { RunAtInstant } from "./SyncedRuns.js";

/** How many of the latest marks the pane's event log lists. */
const LOG_LINES = 8;

/**
 * One run in the player: the 3D room and the 2D map at the instant shown, its figures (time, moves, bumps,
 * progress), the event log up to that instant, what kind of replay it is and, when the re-simulation differs
 * from the recording, where. The player owns the time; the pane only shows an instant it is given.
 */
export class ReplayPane {
  readonly element: HTMLElement;
  private readonly room: RoomView;
  private readonly map: TileMap2D;
  private readonly canvas = h("canvas", { class: "replay-map", role: "img" });
  private readonly roomBox = h("div", { class: "replay-room room" });
  private readonly figures = h("dl", { class: "replay-figures" });
  private readonly log = h("ol", { class: "replay-log", "aria-label": "Events so far" });
  private readonly status = h("p", { class: "replay-status", role: "status" });
  private lastLog = -1;
  private drawn = "";
  /** the belief last shown: the map and the room's floor are drawn again only when it changes */
  private shownBelief: ReturnType<ReplayTimeline["beliefAt"]> = null;

  constructor(
    private readonly timeline: ReplayTimeline,
    readonly runId: number,
  ) {
    const f = timeline.file;
    const kind =
      f.kind === "simulated"
        ? timeline.divergence
          ? "re-simulated: differs from the recording"
          : "re-simulated and checked against the recording"
        : "a physical robot's run: played back as reported, not re-simulated";
    const divergence = timeline.divergence
      ? h("p", { class: "error replay-divergence", role: "alert" }, describeDivergence(timeline.divergence))
      : null;
    this.element = h(
      "section",
      { class: "replay-pane card", "data-run": runId, "aria-label": `Run ${runId}` },
      h(
        "h3",
        {},
        `Run ${runId}: ${f.strategy} strategy in ${f.scene.name}`,
        h("span", { class: "replay-when" }, f.recordedAt > 0 ? ` · ${formatDateTime(f.recordedAt)}` : ""),
      ),
      h("p", { class: `replay-kind replay-kind-${f.kind}` }, kind),
      divergence,
      h(
        "div",
        { class: "replay-views" },
        this.roomBox,
        h("div", { class: "replay-side" }, this.canvas, this.status, this.figures, this.log),
      ),
    );
    this.room = new RoomView(this.roomBox);
    this.room.setScene(timeline.scene);
    this.map = new TileMap2D(this.canvas);
  }

  start(): void {
    this.room.start();
    this.map.start();
  }

  stop(): void {
    this.room.stop();
    this.map.stop();
  }

  /** 3D frames drawn since start. */
  get framesDrawn(): number {
    return this.room.figures.framesDrawn;
  }

  /** A 3D frame is scheduled. */
  get drawing(): boolean {
    return this.room.figures.drawing;
  }

  /** Show the run at `at` (its own play time, and whether it has finished); `jumped`: not from the last one. */
  show(at: RunAtInstant, jumped: boolean): void {
    const tl = this.timeline;
    const snapshot = tl.snapshotAt(at.t);
    const belief = tl.beliefAt(at.t);
    if (snapshot) this.room.showSnapshot(snapshot, jumped ? tl.trailUntil(at.t) : undefined);
    if (belief && belief !== this.shownBelief) {
      this.shownBelief = belief;
      const state = this.stateOf(belief, at.t);
      this.room.setState(state);
      this.map.render(state);
    }
    const { moves, bumps } = tl.figuresAt(at.t);
    const progress = belief?.progress ?? 0;
    // read by people and by the browser tests (the robot's drawn-from pose, the time shown)
    const robot = snapshot?.robot;
    this.element.dataset.t = String(Math.round(at.t));
    this.element.dataset.x = robot ? robot.x.toFixed(3) : "";
    this.element.dataset.y = robot ? robot.y.toFixed(3) : "";
    this.element.dataset.finished = String(at.finished);
    const text = [
      formatPlayTime(at.t),
      String(moves),
      String(bumps),
      percent(progress),
      at.finished ? formatPlayTime(at.finishedAt) : "",
    ].join("|");
    if (text !== this.drawn) {
      this.drawn = text;
      this.figures.replaceChildren(
        ...pair("Time", formatPlayTime(at.t), "time"),
        ...pair("Moves", String(moves), "moves"),
        ...pair("Bumps", String(bumps), "bumps"),
        ...pair("Progress", percent(progress), "progress"),
      );
      const outcome = tl.file.result.outcome;
      this.status.textContent = at.finished
        ? `Finished (${outcome}) at ${formatPlayTime(at.finishedAt)}`
        : `Playing: ${formatPlayTime(at.t)} of ${formatPlayTime(at.finishedAt)}`;
      this.status.classList.toggle("finished", at.finished);
    }
    const upTo = tl.marksUntil(at.t);
    if (upTo !== this.lastLog) {
      this.lastLog = upTo;
      const shown = tl.marks.slice(Math.max(0, upTo - LOG_LINES), upTo).reverse();
      this.log.replaceChildren(
        ...shown.map((m) =>
          h("li", { class: `mark-${m.kind}` }, h("time", {}, formatPlayTime(m.at)), ` ${m.text}`),
        ),
      );
    }
  }

  /** The cleaner's belief as the state the room and the map draw. */
  private stateOf(belief: NonNullable<ReturnType<ReplayTimeline["beliefAt"]>>, t: number): RobotState {
    const f = this.timeline.file;
    const { moves, bumps } = this.timeline.figuresAt(t);
    return {
      robot: f.robot,
      room: f.scene.name,
      phase: belief.phase,
      reason: null,
      message: null,
      pose: belief.pose,
      map: belief.map,
      progress: belief.progress,
      plan: [],
      start: this.timeline.scene.start,
      end: this.timeline.scene.end,
      conditions: {
        temperature: null,
        clock: null,
        maxTemperature: 0,
        window: { from: "00:00", to: "23:59" },
        temperatureOk: true,
        timeOk: true,
        sonar1: null,
        sonar2: null,
      },
      lamp: "unknown",
      robotConnected: true,
      moves,
      bumps,
      user: null,
      // one run: the 3D trail is never cleared by a "new run" while this pane shows it
      startedAt: f.recordedAt,
      endedAt: null,
      ts: t,
    };
  }
}

function pair(label: string, value: string, key: string): HTMLElement[] {
  return [h("dt", {}, label), h("dd", { "data-figure": key }, value)];
}

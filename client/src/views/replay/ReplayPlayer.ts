import type { ApiClient } from "../../ApiClient.js";
import { byId, h, say } from "../../dom.js";
import { RenderLoop } from "../../room/RenderLoop.js";
import { formatPlayTime } from "./formatPlayTime.js";
import { PlayClock, SPEEDS, type Speed } from "./PlayClock.js";
import { ReplayPane } from "./ReplayPane.js";
import { ReplayTimeline, type MarkKind } from "./ReplayTimeline.js";
import { SyncedRuns } from "./SyncedRuns.js";

/** The marks "next event" can be limited to (all: any mark). */
const JUMPS: Array<{ value: string; label: string; kinds: MarkKind[] | null }> = [
  { value: "any", label: "any event", kinds: null },
  { value: "bump", label: "bump", kinds: ["bump"] },
  { value: "obstacle", label: "obstacle learnt", kinds: ["obstacle"] },
  { value: "recheck", label: "re-check", kinds: ["recheck"] },
  { value: "stop", label: "stop or end", kinds: ["stop", "end"] },
];
/** Shift+arrow: this much play time back or forward. */
const STEP_MS = 5000;
/** How long to wait between looks at a run that is still being simulated (a comparison). */
const WAIT_MS = 500;

/** Read-only figures for the browser tests (see testHook.ts). */
export interface ReplayFigures {
  /** 3D frames the runs' rooms drew since the player opened */
  framesDrawn: number;
  /** a frame is scheduled, the player's or a room's (false: the page is idle and draws nothing) */
  drawing: boolean;
}

/**
 * The player page (issue 12): one run, or two side by side on one shared playhead, re-simulated in this
 * browser from their recordings (GET /api/history/{runId}/recording) and checked against them. A timeline
 * with play/pause, speed (0.5× to 50×), seek by dragging and jump to the next event; keyboard: space
 * plays/pauses, ←/→ jump to the previous/next event, Shift+←/→ step 5 s, ↑/↓ change the speed.
 * It shows a new instant only when the playhead moved: every animation frame while playing, once after a
 * seek or a jump, none at all while paused (RenderLoop), so a paused replay costs no CPU.
 */
export class ReplayPlayer {
  private readonly content = byId("replay-content", HTMLElement);
  private readonly message = byId("replay-message", HTMLElement);
  private readonly playButton = h("button", { type: "button", id: "replay-play", class: "primary" }, "Play");
  private readonly seek = h("input", {
    type: "range",
    id: "replay-seek",
    min: 0,
    max: 0,
    step: 100,
    value: 0,
    "aria-label": "Time since START",
  });
  private readonly timeText = h("output", { id: "replay-time", for: "replay-seek" }, "0:00.0");
  private readonly speed = h(
    "select",
    { id: "replay-speed", "aria-label": "Speed" },
    ...SPEEDS.map((s) => h("option", { value: s, selected: s === 1 }, `${s}×`)),
  );
  private readonly jumpKind = h(
    "select",
    { id: "replay-jump-kind", "aria-label": "Jump to" },
    ...JUMPS.map((j) => h("option", { value: j.value }, j.label)),
  );
  private readonly prev = h(
    "button",
    { type: "button", id: "replay-prev", title: "Previous event (←)" },
    "◀",
  );
  private readonly next = h("button", { type: "button", id: "replay-next", title: "Next event (→)" }, "▶");
  private readonly clock = new PlayClock(0);
  private panes: ReplayPane[] = [];
  private timelines: ReplayTimeline[] = [];
  private synced = new SyncedRuns([]);
  private abort = new AbortController();
  private readonly loop = new RenderLoop(() => this.frame());
  private opened = 0;
  /** the playhead moved other than by playing (a seek, a jump): the panes redraw their trails */
  private jumped = true;

  constructor(
    private readonly api: ApiClient,
    private readonly onUnauthorized: () => void,
  ) {}

  /** Open the runs (one, or two side by side); a run still being simulated is waited for. */
  async open(runIds: readonly number[]): Promise<void> {
    this.close();
    const opening = ++this.opened;
    try {
      await this.load(runIds, opening, this.abort.signal);
    } catch (err) {
      // a page left at "Loading…" for ever says nothing: say what went wrong (and stop what had started)
      if (opening !== this.opened) return;
      this.close();
      this.content.replaceChildren();
      say(this.message, `The replay cannot be shown: ${(err as Error).message}`);
    }
  }

  private async load(runIds: readonly number[], opening: number, signal: AbortSignal): Promise<void> {
    say(this.message, null);
    this.content.replaceChildren(h("p", { role: "status" }, "Loading the recordings…"));
    const timelines: ReplayTimeline[] = [];
    for (const id of runIds) {
      const file = await this.fetchRecording(id, signal);
      if (opening !== this.opened) return;
      if (file === null) return;
      this.content.replaceChildren(h("p", { role: "status" }, `Re-simulating run ${id}…`));
      timelines.push(new ReplayTimeline(file));
    }
    this.timelines = timelines;
    this.panes = timelines.map((t, i) => new ReplayPane(t, runIds[i] as number));
    this.synced = new SyncedRuns(timelines.map((t) => t.duration));
    this.clock.setDuration(this.synced.duration);
    this.clock.seek(0);
    this.jumped = true;
    this.clock.setSpeed(1);
    this.speed.value = "1";
    const divergences = timelines.map((t) => t.divergenceAt).filter((t): t is number => t !== null);
    this.clock.pauseAt(divergences.length ? Math.min(...divergences) : null);
    this.seek.max = String(Math.round(this.synced.duration));
    this.content.replaceChildren(
      h(
        "div",
        { class: "replay-controls", role: "group", "aria-label": "Timeline" },
        this.playButton,
        this.prev,
        this.seek,
        this.next,
        this.timeText,
        h("label", {}, "Speed ", this.speed),
        h("label", {}, "Jump to ", this.jumpKind),
      ),
      h(
        "div",
        { class: `replay-panes${this.panes.length > 1 ? " side-by-side" : ""}` },
        ...this.panes.map((p) => p.element),
      ),
      ...(this.panes.length > 1 ? [this.comparison()] : []),
    );
    for (const pane of this.panes) pane.start();
    this.bind(signal);
    // the start shown at once, so that a run that cannot be shown fails here, where open() says why
    this.render();
    this.loop.start();
  }

  close(): void {
    this.opened++;
    this.loop.stop();
    this.abort.abort();
    this.abort = new AbortController();
    this.clock.pause();
    for (const pane of this.panes) pane.stop();
    this.panes = [];
    this.timelines = [];
    this.content.replaceChildren();
  }

  get figures(): ReplayFigures {
    return {
      framesDrawn: this.panes.reduce((sum, p) => sum + p.framesDrawn, 0),
      drawing: this.loop.busy || this.panes.some((p) => p.drawing),
    };
  }

  private bind(signal: AbortSignal): void {
    this.playButton.addEventListener("click", () => this.toggle(), { signal });
    this.seek.addEventListener("input", () => this.seekTo(Number(this.seek.value)), { signal });
    this.speed.addEventListener("change", () => this.clock.setSpeed(Number(this.speed.value) as Speed), {
      signal,
    });
    this.prev.addEventListener("click", () => this.jump(-1), { signal });
    this.next.addEventListener("click", () => this.jump(1), { signal });
    document.addEventListener("keydown", (e) => this.onKey(e), { signal });
  }

  private onKey(e: KeyboardEvent): void {
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    const target = e.target as HTMLElement | null;
    const tag = target?.tagName;
    const typing = tag === "SELECT" || tag === "TEXTAREA" || (tag === "INPUT" && target !== this.seek);
    if (typing || (tag === "BUTTON" && e.key === " ")) return;
    switch (e.key) {
      case " ":
        this.toggle();
        break;
      case "ArrowLeft":
        if (e.shiftKey) this.seekTo(this.clock.t - STEP_MS);
        else this.jump(-1);
        break;
      case "ArrowRight":
        if (e.shiftKey) this.seekTo(this.clock.t + STEP_MS);
        else this.jump(1);
        break;
      case "ArrowUp":
        this.speed.value = String(this.clock.stepSpeed(1));
        break;
      case "ArrowDown":
        this.speed.value = String(this.clock.stepSpeed(-1));
        break;
      default:
        return;
    }
    e.preventDefault();
    this.loop.invalidate();
  }

  /** To the nearest mark after (1) or before (-1) the playhead in any of the runs shown. */
  private jump(direction: 1 | -1): void {
    const kinds = JUMPS.find((j) => j.value === this.jumpKind.value)?.kinds ?? undefined;
    const t = this.clock.t;
    const found = this.timelines
      .map((tl) => (direction > 0 ? tl.nextMark(t, kinds) : tl.previousMark(t, kinds)))
      .filter((m) => m !== null)
      .map((m) => m.at);
    if (found.length === 0) return;
    this.seekTo(direction > 0 ? Math.min(...found) : Math.max(...found));
  }

  private seekTo(t: number): void {
    this.clock.seek(t);
    this.jumped = true;
    this.loop.invalidate();
  }

  /** Play or pause; playing from the end starts over (a jump back to 0). */
  private toggle(): void {
    const atEnd = this.clock.t >= this.clock.duration;
    this.clock.toggle();
    if (atEnd && this.clock.playing) this.jumped = true;
    this.loop.invalidate();
  }

  /** One animation frame: the playhead moves on by the real time since the last one; true while playing. */
  private frame(): boolean {
    const playing = this.clock.frame(performance.now());
    this.render();
    return playing;
  }

  private render(): void {
    const t = this.clock.t;
    const instants = this.synced.at(t);
    this.panes.forEach((pane, i) => pane.show(instants[i] as (typeof instants)[number], this.jumped));
    this.jumped = false;
    if (document.activeElement !== this.seek || this.clock.playing) this.seek.value = String(Math.round(t));
    const text = `${formatPlayTime(t)} / ${formatPlayTime(this.clock.duration)}`;
    if (this.timeText.textContent !== text) this.timeText.textContent = text;
    const word = this.clock.playing ? "Pause" : "Play";
    if (this.playButton.textContent !== word) this.playButton.textContent = word;
    this.content.dataset.t = String(Math.round(t));
    this.content.dataset.playing = String(this.clock.playing);
  }

  /** Side by side: which run finished first and by how much. */
  private comparison(): HTMLElement {
    const first = this.synced.firstToFinish();
    const runs = this.timelines.map((tl, i) => ({
      name: `run ${this.panes[i]?.runId ?? "?"} (${tl.file.strategy})`,
      tl,
    }));
    const lines = runs.map(
      ({ name, tl }) =>
        `${name}: ${tl.file.result.outcome} after ${formatPlayTime(tl.duration)}, ` +
        `${tl.file.result.moves.total} moves, ${tl.file.result.bumps} bumps`,
    );
    const verdict =
      first === null
        ? "Both finished at the same time."
        : `${runs[first]?.name ?? "?"} finished first, ${formatPlayTime(
            Math.abs((runs[0]?.tl.duration ?? 0) - (runs[1]?.tl.duration ?? 0)),
          )} ahead.`;
    return h(
      "div",
      { class: "card replay-verdict", id: "replay-verdict" },
      h("p", {}, verdict),
      h("ul", {}, ...lines.map((l) => h("li", {}, l))),
    );
  }

  /** The run's file; a run still running (a comparison being simulated) is waited for. */
  private async fetchRecording(id: number, signal: AbortSignal) {
    for (let askedAgain = false; ;) {
      const result = await this.api.recording(id);
      if (signal.aborted) return null;
      if (result.ok) return result.value;
      if (result.status === 401) {
        this.onUnauthorized();
        return null;
      }
      const history = result.status === 404 ? await this.api.history(100) : null;
      const row = history?.ok ? history.value.runs.find((r) => r.id === id) : undefined;
      if (row?.outcome === "running") {
        this.content.replaceChildren(h("p", { role: "status" }, `Run ${id} is being simulated…`));
        await new Promise((resolve) => setTimeout(resolve, WAIT_MS));
        if (signal.aborted) return null;
        continue;
      }
      // The run may have ended between the two requests (its recording is saved before its row is
      // finished): a 404 followed by a finished row is asked once more before it counts as "not recorded".
      if (row && !askedAgain) {
        askedAgain = true;
        continue;
      }
      this.content.replaceChildren();
      say(this.message, `Run ${id} cannot be replayed: ${result.error}`);
      return null;
    }
  }
}

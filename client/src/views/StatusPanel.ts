import type { HueLampStatus, StopReason } from "../../../shared/messages.js";
import type { RobotState } from "../../../shared/state.js";
import { byId, h, say, show } from "../dom.js";
import { elapsedMs, formatClockTime, formatDuration } from "../format.js";
import { estimateTimeLeft } from "../timeLeft.js";

/** Words for a stop reason, for when the cleaner sent no sentence of its own. */
const REASON_TEXT: Record<StopReason, string> = {
  user: "stopped from the console",
  temperature: "the temperature is above the limit",
  time: "the clock is outside the working window",
  obstacle: "an obstacle makes the end-point unreachable",
  "sensor-timeout": "a sensor stopped reporting",
  "robot-lost": "the robot stopped answering",
};

/**
 * The dashboard's read-outs of one RobotState: phase and why (the last run's, which a refused START leaves as
 * it was: the refusal is shown beside it with every reason), the two working conditions against their
 * limits (green ok, red not, and said in words too), the lamp ("blinking" while the blinker runs, else as
 * the Hue bridge reports it), and how far the run has got: the progress bar, the time it has taken and an
 * estimate of the time left.
 */
export class StatusPanel {
  private readonly phase = byId("phase", HTMLElement);
  private readonly reason = byId("reason", HTMLElement);
  private readonly temperature = byId("temperature", HTMLElement);
  private readonly clock = byId("clock", HTMLElement);
  private readonly lamp = byId("lamp", HTMLElement);
  private readonly robotLink = byId("robot-link", HTMLElement);
  private readonly moves = byId("moves", HTMLElement);
  private readonly bumps = byId("bumps", HTMLElement);
  private readonly progress = byId("progress", HTMLElement);
  private readonly progressBar = byId("progress-bar", HTMLProgressElement);
  private readonly elapsed = byId("elapsed", HTMLElement);
  private readonly timeLeft = byId("time-left", HTMLElement);
  private readonly lampNote = byId("lamp-note", HTMLElement);
  private readonly stopBanner = byId("stop-reason", HTMLElement);
  private readonly refusalRow = byId("refusal-row", HTMLElement);
  private readonly refusal = byId("refusal", HTMLElement);
  private hue: HueLampStatus | null = null;
  private state: RobotState | null = null;

  /** The bridge's word on the lamp: when it answers, the bulb shows what the lamp really is. */
  renderHue(status: HueLampStatus): void {
    this.hue = status;
    if (this.state) this.renderLamp(this.state);
  }

  render(state: RobotState): void {
    this.state = state;
    setText(this.phase, state.phase);
    this.phase.dataset.phase = state.phase;
    this.reason.dataset.reason = state.reason ?? "";
    setText(this.reason, state.message ?? (state.reason ? REASON_TEXT[state.reason] : "—"));
    this.renderRefusal(state.refusal ?? null);

    const c = state.conditions;
    const limit = `max ${c.maxTemperature.toFixed(1)} °C`;
    const temp = c.temperature === null ? "no reading" : `${c.temperature.toFixed(1)} °C`;
    condition(this.temperature, `${temp} (${limit})`, c.temperatureOk, "too hot");
    const window = `window ${c.window.from}–${c.window.to}`;
    condition(this.clock, `${c.clock ?? "no reading"} (${window})`, c.timeOk, "outside the window");

    this.renderLamp(state);
    setText(this.robotLink, state.robotConnected ? "connected" : "not connected");
    this.robotLink.dataset.ok = String(state.robotConnected);
    setText(this.moves, String(state.moves));
    setText(this.bumps, String(state.bumps));
    const percent = Math.round(state.progress * 100);
    setText(this.progress, `${percent} %`);
    this.progressBar.value = state.progress;
    this.progressBar.setAttribute("aria-valuetext", `${percent} percent cleaned`);

    const elapsed = elapsedMs(state.phase, state.startedAt, state.endedAt, state.ts);
    setText(this.elapsed, elapsed === null ? "—" : formatDuration(elapsed));
    setText(this.timeLeft, timeLeftText(state));
    // A stop is said in a sentence where the eye is, the cleaner's own when it gave one.
    const why = state.message ?? (state.reason ? REASON_TEXT[state.reason] : null);
    say(this.stopBanner, state.phase === "stopped" && why ? `Stopped: ${why}` : null);
  }

  /** The last refused START since the last accepted one: when, and every reason that held. */
  private renderRefusal(refusal: { reasons: string[]; at: number } | null): void {
    show(this.refusalRow, refusal !== null);
    const key = refusal ? `${refusal.at}|${refusal.reasons.join("|")}` : "";
    if (this.refusal.dataset.key === key) return;
    this.refusal.dataset.key = key;
    if (!refusal) return this.refusal.replaceChildren();
    const n = refusal.reasons.length;
    this.refusal.replaceChildren(
      `refused at ${formatClockTime(refusal.at)}, ${n === 1 ? "1 reason" : `${n} reasons`}:`,
      h("ul", { class: "reasons" }, ...refusal.reasons.map((why) => h("li", {}, why))),
    );
  }

  private renderLamp(state: RobotState): void {
    const hue = this.hue;
    const confirmed = hue && hue.reachable && hue.on !== null ? (hue.on ? "on" : "off") : null;
    const lamp = confirmed ?? state.lamp;
    // While a run goes on the blinker switches it every blinkMs: "blinking" is what a person sees.
    const blinking = state.phase === "cleaning" || state.phase === "returning";
    setText(this.lamp, blinking ? "blinking" : lamp);
    this.lamp.dataset.lamp = lamp;
    this.lamp.dataset.blinking = String(blinking);
    // The adapter's own report when this page hears it, else what the cleaner relays in its state.
    const health = hue ?? state.lampStatus ?? null;
    say(
      this.lampNote,
      health && !health.reachable
        ? `the Hue bridge does not answer${health.error ? `: ${health.error}` : ""}`
        : (health?.error ?? null),
    );
  }
}

/** "about 1 min 05 s" from what remains to be cleaned; "estimating…" until the run has a pace. */
function timeLeftText(state: RobotState): string {
  if (state.phase !== "cleaning" && state.phase !== "returning") return "—";
  const left = estimateTimeLeft(state);
  if (left === null) return "estimating…";
  const about = `about ${formatDuration(left)}`;
  return state.phase === "returning" ? `${about}, heading for the end-point` : about;
}

/** Rewrite only when the text changes, so aria-live regions speak only news. */
function setText(el: HTMLElement, text: string): void {
  if (el.textContent !== text) el.textContent = text;
}

function condition(el: HTMLElement, text: string, ok: boolean, whyNot: string): void {
  setText(el, ok ? `✓ ${text}` : `✗ ${text}: ${whyNot}`);
  el.dataset.ok = String(ok);
  el.classList.toggle("ok", ok);
  el.classList.toggle("bad", !ok);
}

import type { StopReason } from "../../../shared/messages.js";
import type { RobotState } from "../../../shared/state.js";
import { byId } from "../dom.js";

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
 * The dashboard's read-outs of one RobotState: phase and why, the two working conditions against their
 * limits (green ok, red not, and said in words too), the lamp, and how far the run has got.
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

  render(state: RobotState): void {
    setText(this.phase, state.phase);
    this.phase.dataset.phase = state.phase;
    this.reason.dataset.reason = state.reason ?? "";
    setText(this.reason, state.message ?? (state.reason ? REASON_TEXT[state.reason] : "—"));

    const c = state.conditions;
    const limit = `max ${c.maxTemperature.toFixed(1)} °C`;
    const temp = c.temperature === null ? "no reading" : `${c.temperature.toFixed(1)} °C`;
    condition(this.temperature, `${temp} (${limit})`, c.temperatureOk, "too hot");
    const window = `window ${c.window.from}–${c.window.to}`;
    condition(this.clock, `${c.clock ?? "no reading"} (${window})`, c.timeOk, "outside the window");

    setText(this.lamp, state.lamp);
    this.lamp.dataset.lamp = state.lamp;
    setText(this.robotLink, state.robotConnected ? "connected" : "not connected");
    this.robotLink.dataset.ok = String(state.robotConnected);
    setText(this.moves, String(state.moves));
    setText(this.bumps, String(state.bumps));
    const percent = Math.round(state.progress * 100);
    setText(this.progress, `${percent} %`);
    this.progressBar.value = state.progress;
    this.progressBar.setAttribute("aria-valuetext", `${percent} percent cleaned`);
  }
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

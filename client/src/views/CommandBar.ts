import type { RobotPresence } from "../../../shared/messages.js";
import type { RobotState } from "../../../shared/state.js";
import type { ApiClient } from "../ApiClient.js";
import { byId, h, say } from "../dom.js";
import { commandAvailability, type Availability } from "./commandAvailability.js";
import { Notice } from "./Notice.js";

export interface CommandBarEvents {
  /** the session is gone: back to the login form */
  expired(): void;
  /** a command's answer holds news the state will carry (a refusal, a carry-back's new state) */
  state(state: RobotState | null): void;
}

/** A banner of the last command's answer, kept while what it says still holds. */
interface Banner {
  holds(state: RobotState): boolean;
  /** the state has shown it true at least once (a banner is not dropped by a state that predates it) */
  seen: boolean;
}

const running = (s: RobotState) => s.phase === "cleaning" || s.phase === "returning";

/**
 * START and STOP, the only commands a console user has (no manual drive, ARCHITECTURE.md §1), and "carry
 * back", the person lifting the simulated robot onto its start point. Each is enabled only when it would be
 * taken, and says why not in words next to it (the cleaner's own reasons for START). "START accepted" stays
 * while the run it started goes on; a refused START is shown by the status beside the last outcome.
 */
export class CommandBar {
  private readonly start = byId("start", HTMLButtonElement);
  private readonly stop = byId("stop", HTMLButtonElement);
  private readonly carry = byId("carry-back", HTMLButtonElement);
  private readonly startWhy = byId("start-why", HTMLElement);
  private readonly carryWhy = byId("carry-why", HTMLElement);
  private readonly message: Notice;
  private readonly abort = new AbortController();
  private state: RobotState | null = null;
  private presence: RobotPresence = {};
  private banner: Banner | null = null;
  private busy = false;

  constructor(
    private readonly api: ApiClient,
    private readonly events: CommandBarEvents,
  ) {
    this.message = new Notice(byId("cmd-message", HTMLElement), () => events.expired());
  }

  bind(): void {
    const { signal } = this.abort;
    this.start.addEventListener("click", () => void this.send("start"), { signal });
    this.stop.addEventListener("click", () => void this.send("stop"), { signal });
    this.carry.addEventListener("click", () => void this.carryBack(), { signal });
    this.message.clear();
    this.render();
  }

  unbind(): void {
    this.abort.abort();
  }

  /** A new robot is watched: nothing said about the last one holds. */
  reset(): void {
    this.state = null;
    this.banner = null;
    this.message.clear();
    this.render();
  }

  setState(state: RobotState): void {
    this.state = state;
    const banner = this.banner;
    if (banner?.holds(state)) banner.seen = true;
    else if (banner?.seen) {
      this.banner = null;
      this.message.clear();
    }
    this.render();
  }

  setPresence(presence: RobotPresence): void {
    this.presence = presence;
    this.render();
  }

  private render(): void {
    const can = commandAvailability(this.state, this.presence);
    apply(this.start, can.start, this.busy);
    apply(this.stop, can.stop, this.busy);
    apply(this.carry, can.carryBack, this.busy);
    reasons(this.startWhy, "START is not possible now:", can.start);
    reasons(this.carryWhy, "Carry back is not possible now:", can.carryBack);
  }

  private async send(cmd: "start" | "stop"): Promise<void> {
    const result = await this.busyWhile(() => this.api.command(cmd));
    const word = cmd.toUpperCase();
    if (result.ok && !result.value.accepted) {
      // The state's refusal shows every reason beside the last outcome; fetch it, not wait for it.
      this.message.clear();
      this.events.state(null);
      return;
    }
    if (!this.message.report(result, `${word} accepted`, `${word} failed`)) return;
    this.banner = { holds: cmd === "start" ? running : (s) => s.phase === "stopped", seen: false };
  }

  private async carryBack(): Promise<void> {
    const result = await this.busyWhile(() => this.api.carryBack());
    if (!this.message.report(result, "Carried back: the robot is on its start point.", "Not carried back"))
      return;
    this.banner = { holds: (s) => s.phase === "idle", seen: false };
    if (result.ok) this.events.state(result.value);
  }

  private async busyWhile<T>(work: () => Promise<T>): Promise<T> {
    this.busy = true;
    this.render();
    try {
      return await work();
    } finally {
      this.busy = false;
      this.render();
    }
  }
}

function apply(button: HTMLButtonElement, can: Availability, busy: boolean): void {
  button.disabled = busy || !can.enabled;
  button.title = can.enabled ? "" : can.why.join("; ");
}

/** "START is not possible now:" and one line a reason, where the eye is, not only in a tooltip. */
function reasons(el: HTMLElement, lead: string, can: Availability): void {
  if (can.enabled) {
    delete el.dataset.text;
    return say(el, null);
  }
  const text = `${lead} ${can.why.join("; ")}`;
  if (el.dataset.text === text) return;
  el.dataset.text = text;
  el.replaceChildren(lead, h("ul", {}, ...can.why.map((why) => h("li", {}, why))));
  el.hidden = false;
}

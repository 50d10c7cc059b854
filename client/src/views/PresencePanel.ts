import type { Presence, RobotPresence } from "../../../shared/messages.js";
import { ROBOT_COMPONENTS, type RobotComponent } from "../../../shared/topics.js";
import { byId, say } from "../dom.js";

/** What a person loses when a component is offline, said next to its name. */
const CONSEQUENCE: Record<RobotComponent, string> = {
  cleaner: "START and STOP get no answer",
  blinker: "the lamp does not blink",
  robot: "the robot cannot be driven",
  sim: "the room is not simulated",
};

/**
 * The watched robot's components as their presence says (retained messages and last wills): one line in
 * the status card, and a banner ("cleaner offline: START and STOP get no answer") while any is offline.
 */
export class PresencePanel {
  private readonly line = byId("presence", HTMLElement);
  private readonly banner = byId("offline", HTMLElement);
  private presence: RobotPresence = {};

  /** A new robot is watched: what the robot list said of it, until its live presence arrives. */
  reset(presence: RobotPresence = {}): void {
    this.presence = { ...presence };
    this.render();
  }

  update(presence: Presence): void {
    const component = presence.component as RobotComponent;
    if (!ROBOT_COMPONENTS.includes(component)) return;
    this.presence = { ...this.presence, [component]: { online: presence.online, at: presence.at } };
    this.render();
  }

  private render(): void {
    const known = ROBOT_COMPONENTS.filter((c) => this.presence[c] !== undefined);
    const offline = known.filter((c) => this.presence[c]?.online === false);
    this.line.textContent =
      known.length === 0
        ? "—"
        : known.map((c) => `${c} ${this.presence[c]?.online ? "online" : "offline"}`).join(", ");
    this.line.dataset.ok = String(offline.length === 0);
    this.banner.dataset.offline = offline.join(" ");
    say(
      this.banner,
      offline.length ? offline.map((c) => `${c} offline: ${CONSEQUENCE[c]}`).join(". ") : null,
    );
  }
}

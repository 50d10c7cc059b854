import type { Scene } from "../../../shared/scene.js";
import type { RobotState, SimSnapshot } from "../../../shared/state.js";
import { DEFAULT_ROBOT_ID } from "../../../shared/topics.js";
import type { ApiClient } from "../ApiClient.js";
import type { Session } from "../apiSchemas.js";
import { byId, say, show } from "../dom.js";
import { LiveLink, liveUrl } from "../live/LiveLink.js";
import { RoomView } from "../room/RoomView.js";
import { installTestHook, removeTestHook } from "../testHook.js";
import { CommandBar } from "./CommandBar.js";
import { DevicesPanel } from "./DevicesPanel.js";
import { renderLegend } from "./Legend.js";
import { StatusPanel } from "./StatusPanel.js";

const SESSION_ENDED = "Your session has ended; please log in again.";

/**
 * The logged-in page: commands, status, the 3D room and the simulated devices, fed by the read-only MQTT
 * link (and one GET for the state at load). Built at login and torn down at logout.
 */
export class Dashboard {
  private readonly status = new StatusPanel();
  private readonly commands: CommandBar;
  private readonly devices: DevicesPanel;
  private readonly room: RoomView;
  private readonly live: LiveLink;
  private readonly banner = byId("conn-banner", HTMLElement);
  private readonly cameraToggle = byId("camera-toggle", HTMLButtonElement);
  private readonly logoutButton = byId("logout", HTMLButtonElement);
  private readonly abort = new AbortController();
  private state: RobotState | null = null;
  private lastSessionCheck = 0;
  private left = false;

  constructor(
    private readonly api: ApiClient,
    private readonly session: Session,
    /** called after logout, or when the server says the session is gone (with a message then) */
    private readonly onLeave: (message: string | null) => void,
  ) {
    const expired = () => this.leave(SESSION_ENDED);
    this.commands = new CommandBar(api, expired);
    this.devices = new DevicesPanel(api, expired);
    this.room = new RoomView(byId("room", HTMLElement));
    this.live = new LiveLink(liveUrl(window.location), DEFAULT_ROBOT_ID, {
      onState: (s) => this.applyState(s, "live"),
      onScene: (s: Scene) => this.room.setScene(s),
      onSnapshot: (s: SimSnapshot) => this.room.pushSnapshot(s),
      onConnection: (up) => this.onConnection(up),
    });
  }

  start(): void {
    byId("user-name", HTMLElement).textContent = `${this.session.user.name} (${this.session.user.role})`;
    show(this.logoutButton, true);
    renderLegend(byId("legend", HTMLElement));
    this.commands.bind();
    this.devices.bind();
    const { signal } = this.abort;
    this.logoutButton.addEventListener("click", () => void this.logout(), { signal });
    this.cameraToggle.addEventListener("click", () => this.toggleCamera(), { signal });
    say(
      byId("room-fallback", HTMLElement),
      this.room.start() ? null : "The 3D view needs WebGL, which is off.",
    );
    this.live.start();
    installTestHook(() => ({ ...this.room.figures, droppedMessages: this.live.dropped }));
    void this.fetchState();
  }

  stop(): void {
    this.abort.abort();
    this.commands.unbind();
    this.devices.unbind();
    this.live.stop();
    this.room.stop();
    removeTestHook();
    show(this.banner, false);
    show(this.logoutButton, false);
    this.cameraToggle.setAttribute("aria-pressed", "false");
    this.cameraToggle.textContent = "Follow robot";
    byId("user-name", HTMLElement).textContent = "";
  }

  /**
   * The banner says the live link is down (mqtt.js keeps retrying). The broker also drops the link when the
   * session ends (logout in another tab, expiry): then retrying is pointless, so check, at most every 5 s.
   */
  private onConnection(up: boolean): void {
    show(this.banner, !up);
    if (up || performance.now() - this.lastSessionCheck < 5000) return;
    this.lastSessionCheck = performance.now();
    void this.api.session().then((result) => {
      if (!result.ok && result.status === 401) this.leave(SESSION_ENDED);
    });
  }

  private async fetchState(): Promise<void> {
    const result = await this.api.robotState();
    if (result.ok) this.applyState(result.value, "fetch");
    else if (result.status === 401) this.leave(SESSION_ENDED);
  }

  /**
   * The broker delivers states in order, so a live one always wins. The one GET at load may cross the
   * retained message: it is used only when it is newer. (ts alone cannot order states across a server
   * restart, when the cleaner's clock starts again.)
   */
  private applyState(state: RobotState, from: "live" | "fetch"): void {
    if (from === "fetch" && this.state && state.ts <= this.state.ts) return;
    this.state = state;
    this.status.render(state);
    this.room.setState(state);
  }

  private toggleCamera(): void {
    const mode = this.room.toggleCamera();
    this.cameraToggle.setAttribute("aria-pressed", String(mode === "follow"));
    this.cameraToggle.textContent = mode === "follow" ? "Top view" : "Follow robot";
  }

  private async logout(): Promise<void> {
    this.logoutButton.disabled = true;
    await this.api.logout();
    this.logoutButton.disabled = false;
    this.leave(null);
  }

  private leave(message: string | null): void {
    if (this.left) return;
    this.left = true;
    this.stop();
    this.onLeave(message);
  }
}

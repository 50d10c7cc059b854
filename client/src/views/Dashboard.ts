import type { SessionInfo } from "../../../shared/api.js";
import type { HueLampStatus, LogEntry, Presence, RobotPresence } from "../../../shared/messages.js";
import type { SavedMap } from "../../../shared/savedMap.js";
import type { Scene } from "../../../shared/scene.js";
import type { RobotState, SimSnapshot } from "../../../shared/state.js";
import type { ApiClient } from "../ApiClient.js";
import { byId, say, show } from "../dom.js";
import { LiveLink, liveUrl } from "../live/LiveLink.js";
import { RoomView } from "../room/RoomView.js";
import type { TestFigures } from "../testHook.js";
import { CommandBar } from "./CommandBar.js";
import { DevicesPanel } from "./DevicesPanel.js";
import { EventLog } from "./EventLog.js";
import { renderLegend } from "./Legend.js";
import { PresencePanel } from "./PresencePanel.js";
import { StatusPanel } from "./StatusPanel.js";
import { TileMap2D } from "./TileMap2D.js";
import { ViewTabs } from "./ViewTabs.js";
import { withSavedMap } from "./withSavedMap.js";
import { presenceAfterList } from "./presenceAfterList.js";

export interface DashboardEvents {
  /** the session is gone (logout elsewhere, expiry, a removed user): back to the login form */
  expired(): void;
  /** every state of the watched robot (the history page refreshes when a run ends) */
  state(state: RobotState): void;
  /** the live link came up or went down */
  connection(up: boolean): void;
}

/**
 * The logged-in page: robot selector, commands, status, the 3D room and the 2D map, the event log and (for
 * admins) the simulated devices, fed by the read-only MQTT link and one GET of state and log at load.
 * Built at login and torn down at logout.
 */
export class Dashboard {
  private readonly status = new StatusPanel();
  private readonly log = new EventLog();
  private readonly presence = new PresencePanel();
  /** every robot heard of (robot list, presence), with what the list said of its components */
  private readonly known = new Map<string, RobotPresence>();
  private readonly commands: CommandBar;
  private readonly devices: DevicesPanel;
  private readonly room: RoomView;
  private readonly map = new TileMap2D(byId("tile-map", HTMLCanvasElement));
  private readonly mapNote = byId("map-note", HTMLElement);
  private readonly tabs = new ViewTabs();
  /** the watched robot's room's saved map, drawn before the first START (withSavedMap) */
  private saved: { room: string; map: SavedMap | null } | null = null;
  private live: LiveLink | null = null;
  private readonly robotSelect = byId("robot-select", HTMLSelectElement);
  private readonly cameraToggle = byId("camera-toggle", HTMLButtonElement);
  private readonly abort = new AbortController();
  private state: RobotState | null = null;
  private wasDown = false;

  constructor(
    private readonly api: ApiClient,
    private readonly session: SessionInfo,
    private readonly events: DashboardEvents,
  ) {
    this.commands = new CommandBar(api, {
      expired: () => events.expired(),
      state: (s) => (s ? this.applyState(s, "fetch") : void this.fetchState()),
    });
    this.devices = new DevicesPanel(api, () => events.expired());
    this.room = new RoomView(byId("room", HTMLElement));
  }

  start(): void {
    renderLegend(byId("legend", HTMLElement));
    this.commands.bind();
    this.tabs.bind();
    const admin = this.session.user.role === "admin";
    show(byId("devices", HTMLElement), admin);
    if (admin) this.devices.bind();
    const { signal } = this.abort;
    this.cameraToggle.addEventListener("click", () => this.toggleCamera(), { signal });
    this.robotSelect.addEventListener("change", () => this.watch(this.robotSelect.value), { signal });
    say(
      byId("room-fallback", HTMLElement),
      this.room.start() ? null : "The 3D view needs WebGL, which is off.",
    );
    this.map.start();
    this.watch(this.api.robot);
    void this.listRobots();
  }

  stop(): void {
    this.abort.abort();
    this.commands.unbind();
    this.tabs.unbind();
    this.devices.unbind();
    this.live?.stop();
    this.live = null;
    this.room.stop();
    this.map.stop();
    this.log.clear();
    this.cameraToggle.setAttribute("aria-pressed", "false");
    this.cameraToggle.textContent = "Follow robot";
  }

  /** What the 3D view draws and what the live link dropped, for the test hook (testHook.ts). */
  get figures(): Omit<TestFigures, "replay"> {
    return { ...this.room.figures, droppedMessages: this.live?.dropped ?? 0 };
  }

  /** Follow one robot: its live topics, its state and log; START and STOP go to it. */
  private watch(robot: string): void {
    this.api.setRobot(robot);
    this.state = null;
    this.saved = null;
    this.log.clear();
    this.commands.reset();
    this.showPresence();
    this.live?.stop();
    this.live = new LiveLink(liveUrl(window.location), robot, {
      onState: (s) => this.applyState(s, "live"),
      onScene: (s: Scene) => this.room.setScene(s),
      onSnapshot: (s: SimSnapshot) => this.room.pushSnapshot(s),
      onLog: (e: LogEntry) => this.log.add(e),
      onHueStatus: (st: HueLampStatus) => this.status.renderHue(st),
      onConnection: (up) => this.onConnection(up),
      onPresence: (id, p) => this.onPresence(id, p),
    });
    this.live.start();
    void this.fetchState();
    void this.fetchLog();
  }

  /**
   * The robot selector lists every robot that has reported a state or a presence (a fleet). When the
   * robot watched by default has never reported and others have, the first of them is watched instead.
   */
  private async listRobots(): Promise<void> {
    const result = await this.api.robots();
    if (!result.ok) return;
    // before the answer, `known` holds only what the live link said: that wins (presenceAfterList)
    for (const entry of result.value)
      this.known.set(entry.robot, presenceAfterList(entry.presence, this.known.get(entry.robot)));
    const first = result.value[0]?.robot;
    if (first !== undefined && !this.known.has(this.api.robot) && this.state === null) this.watch(first);
    else this.showPresence();
    this.renderSelector();
  }

  /** A component of some robot said online/offline: shown for the watched robot, learnt for the selector. */
  private onPresence(robot: string, presence: Presence): void {
    const before = this.known.get(robot);
    this.known.set(robot, { ...before, [presence.component]: { online: presence.online, at: presence.at } });
    if (robot === this.api.robot) {
      this.presence.update(presence);
      this.commands.setPresence(this.known.get(robot) ?? {});
    }
    if (!before) this.renderSelector();
  }

  private showPresence(): void {
    const presence = this.known.get(this.api.robot) ?? {};
    this.presence.reset(presence);
    this.commands.setPresence(presence);
  }

  private renderSelector(): void {
    const ids = [...new Set([this.api.robot, ...this.known.keys()])].sort();
    this.robotSelect.replaceChildren(
      ...ids.map((id) => {
        const option = document.createElement("option");
        option.value = id;
        option.textContent = id;
        option.selected = id === this.api.robot;
        return option;
      }),
    );
    this.robotSelect.disabled = ids.length < 2;
  }

  private onConnection(up: boolean): void {
    this.events.connection(up);
    if (!up) {
      this.wasDown = true;
      return;
    }
    // Lines published while the link was down are not retained: fetch the recent ones again.
    if (this.wasDown) void this.fetchLog();
    this.wasDown = false;
  }

  private async fetchState(): Promise<void> {
    const robot = this.api.robot;
    const result = await this.api.robotState();
    if (robot !== this.api.robot) return;
    if (result.ok) this.applyState(result.value, "fetch");
    else if (result.status === 401) this.events.expired();
  }

  private async fetchLog(): Promise<void> {
    const robot = this.api.robot;
    const result = await this.api.robotLog();
    if (robot === this.api.robot && result.ok) this.log.load(result.value.entries);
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
    this.commands.setState(state);
    this.draw();
    this.events.state(state);
    if (state.phase === "idle" && state.startedAt === null && this.saved?.room !== state.room)
      void this.fetchSavedMap(state.room);
  }

  /** The 3D floor and the 2D map: the cleaner's map, or before the first START the room's saved one. */
  private draw(): void {
    if (!this.state) return;
    const shown = withSavedMap(this.state, this.saved?.room === this.state.room ? this.saved.map : null);
    this.room.setState(shown.state);
    this.map.render(shown.state);
    say(this.mapNote, shown.saved ? "The saved map of this room: the next START begins from it." : null);
  }

  private async fetchSavedMap(room: string): Promise<void> {
    const robot = this.api.robot;
    this.saved = { room, map: null };
    const result = await this.api.savedMap(room);
    if (robot !== this.api.robot || this.saved.room !== room) return;
    if (result.ok) {
      this.saved = { room, map: result.value };
      this.draw();
    } else if (result.status === 401) this.events.expired();
  }

  private toggleCamera(): void {
    const mode = this.room.toggleCamera();
    this.cameraToggle.setAttribute("aria-pressed", String(mode === "follow"));
    this.cameraToggle.textContent = mode === "follow" ? "Top view" : "Follow robot";
  }
}

import type { SessionInfo } from "../../shared/api.js";
import type { RobotState } from "../../shared/state.js";
import type { ApiClient } from "./ApiClient.js";
import { byId, show } from "./dom.js";
import { installTestHook, removeTestHook } from "./testHook.js";
import { Dashboard } from "./views/Dashboard.js";
import { HistoryView } from "./views/HistoryView.js";
import { ReplayPlayer } from "./views/replay/ReplayPlayer.js";
import { RoomsPage } from "./views/rooms/RoomsPage.js";
import { SettingsView } from "./views/SettingsView.js";

export type Page = "dashboard" | "history" | "rooms" | "settings" | "replay";

const PATHS: Record<Page, string> = {
  dashboard: "/",
  history: "/history",
  rooms: "/rooms",
  settings: "/settings",
  replay: "/replay",
};
const TITLES: Record<Page, string> = {
  dashboard: "Dashboard",
  history: "History",
  rooms: "Rooms",
  settings: "Settings",
  replay: "Replay",
};
/** where the focus goes when a page is opened from the menu (screen readers then read its heading) */
const HEADINGS: Record<Page, string> = {
  dashboard: "dashboard-title",
  history: "history-title",
  rooms: "rooms-page-title",
  settings: "settings-page-title",
  replay: "replay-title",
};

export function pageOf(pathname: string): Page {
  if (pathname.startsWith("/history")) return "history";
  if (pathname.startsWith("/rooms")) return "rooms";
  if (pathname.startsWith("/settings")) return "settings";
  if (pathname.startsWith("/replay")) return "replay";
  return "dashboard";
}

/** The run ids of /replay?runs=1,2 (at most two; anything else is left out). */
function runsOf(search: string): number[] {
  const raw = new URLSearchParams(search).get("runs") ?? "";
  return raw
    .split(",")
    .filter((s) => /^[0-9]{1,12}$/.test(s))
    .map(Number)
    .slice(0, 2);
}

const SESSION_ENDED = "Your session has ended; please log in again.";

/**
 * The logged-in console: the top bar (pages, who is logged in, logout), the "connection lost" banner, and
 * the three pages: dashboard, run history, settings (admins). The dashboard keeps running while another
 * page is shown, so its live link and log stay current. Built at login, torn down at logout.
 */
export class Shell {
  private readonly dashboard: Dashboard;
  private readonly history: HistoryView;
  private readonly settings: SettingsView | null;
  /** the room library and editor: admins only (operators see neither the entry nor the page) */
  private readonly rooms: RoomsPage | null;
  private readonly player: ReplayPlayer;
  private readonly banner = byId("conn-banner", HTMLElement);
  private readonly nav = byId("nav", HTMLElement);
  private readonly logoutButton = byId("logout", HTMLButtonElement);
  private readonly sections: Record<Page, HTMLElement> = {
    dashboard: byId("dashboard", HTMLElement),
    history: byId("history-view", HTMLElement),
    rooms: byId("rooms-view", HTMLElement),
    settings: byId("settings-view", HTMLElement),
    replay: byId("replay-view", HTMLElement),
  };
  private readonly abort = new AbortController();
  private page: Page = "dashboard";
  private lastPhase: string | null = null;
  private lastSessionCheck = 0;
  private left = false;

  constructor(
    private readonly api: ApiClient,
    private readonly session: SessionInfo,
    /** called after logout, or when the server says the session is gone (with a message then) */
    private readonly onLeave: (message: string | null) => void,
  ) {
    const expired = () => this.leave(SESSION_ENDED);
    this.dashboard = new Dashboard(api, session, {
      expired,
      state: (s) => this.onState(s),
      connection: (up) => this.onConnection(up),
    });
    this.player = new ReplayPlayer(api, expired);
    this.history = new HistoryView(api, expired, session.user.role === "admin", (runIds) =>
      this.openReplay(runIds),
    );
    const admin = session.user.role === "admin";
    this.settings = admin ? new SettingsView(api, session.user.name, expired) : null;
    this.rooms = admin ? new RoomsPage(api, expired) : null;
  }

  start(page: Page): void {
    byId("user-name", HTMLElement).textContent = `${this.session.user.name} (${this.session.user.role})`;
    show(this.logoutButton, true);
    show(this.nav, true);
    show(byId("nav-settings", HTMLElement), this.settings !== null);
    show(byId("nav-rooms", HTMLElement), this.rooms !== null);
    const { signal } = this.abort;
    this.logoutButton.addEventListener("click", () => void this.logout(), { signal });
    // the menu's links and the pages' own ("Back to the history")
    for (const link of document.querySelectorAll<HTMLAnchorElement>("a[data-page]"))
      link.addEventListener(
        "click",
        (e) => {
          if (e.button !== 0 || e.metaKey || e.ctrlKey || e.shiftKey || e.altKey) return;
          e.preventDefault();
          this.go(link.dataset.page as Page, true);
        },
        { signal },
      );
    window.addEventListener("popstate", () => this.go(pageOf(window.location.pathname), false), { signal });
    this.history.bind();
    this.dashboard.start();
    installTestHook(() => ({ ...this.dashboard.figures, replay: this.player.figures }));
    this.go(page, false);
  }

  stop(): void {
    this.abort.abort();
    this.dashboard.stop();
    removeTestHook();
    this.history.unbind();
    this.player.close();
    this.settings?.close();
    this.rooms?.close();
    for (const el of Object.values(this.sections)) show(el, false);
    show(this.banner, false);
    show(this.logoutButton, false);
    show(this.nav, false);
    byId("user-name", HTMLElement).textContent = "";
  }

  /** Show one page; `push` adds it to the browser's history (Back works). */
  go(page: Page, push: boolean): void {
    if (page === "settings" && !this.settings) page = "dashboard";
    if (page === "rooms" && !this.rooms) page = "dashboard";
    const previous = this.page;
    this.page = page;
    if (push && window.location.pathname !== PATHS[page]) window.history.pushState({}, "", PATHS[page]);
    else if (!push && window.location.pathname !== PATHS[page])
      window.history.replaceState({}, "", PATHS[page]);
    for (const [name, el] of Object.entries(this.sections)) show(el, name === page);
    for (const link of this.nav.querySelectorAll<HTMLAnchorElement>("a[data-page]"))
      if (link.dataset.page === page) link.setAttribute("aria-current", "page");
      else link.removeAttribute("aria-current");
    document.title = `${TITLES[page]} · DDR Cleaner`;
    if (previous === "settings" && page !== "settings") this.settings?.close();
    if (previous === "rooms" && page !== "rooms") this.rooms?.close();
    if (previous === "replay" && page !== "replay") this.player.close();
    if (page === "replay") void this.player.open(runsOf(window.location.search));
    if (page === "history") void this.history.refresh();
    if (page === "settings") void this.settings?.open();
    if (page === "rooms" && previous !== "rooms") void this.rooms?.open();
    if (push) byId(HEADINGS[page], HTMLElement).focus();
  }

  /** The player on these runs (one, or two side by side): /replay?runs=1,2, so Back returns to History. */
  openReplay(runIds: readonly number[]): void {
    window.history.pushState({}, "", `${PATHS.replay}?runs=${runIds.join(",")}`);
    this.go("replay", false);
    byId(HEADINGS.replay, HTMLElement).focus();
  }

  /** A run that ends while the history is shown appears there at once. */
  private onState(state: RobotState): void {
    const phase = state.phase;
    if (this.page === "history" && this.lastPhase !== null && phase !== this.lastPhase)
      void this.history.refresh();
    this.lastPhase = phase;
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

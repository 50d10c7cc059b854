import { ApiClient } from "./ApiClient.js";
import type { Session } from "./apiSchemas.js";
import { byId, say, show } from "./dom.js";
import { Dashboard } from "./views/Dashboard.js";
import { LoginView } from "./views/LoginView.js";

/**
 * The page's entry: ask the server whether this browser already has a session (GET /api/session), then
 * show the dashboard (200) or the login form (401), and switch between the two at login and logout.
 */
const api = new ApiClient();
const views = {
  boot: byId("boot", HTMLElement),
  login: byId("login-view", HTMLElement),
  dashboard: byId("dashboard", HTMLElement),
};
let dashboard: Dashboard | null = null;
const login = new LoginView(api, openDashboard);

function showOnly(name: keyof typeof views): void {
  for (const [key, el] of Object.entries(views)) show(el, key === name);
}

function openDashboard(session: Session): void {
  dashboard?.stop();
  showOnly("dashboard");
  dashboard = new Dashboard(api, session, openLogin);
  dashboard.start();
  byId("start", HTMLButtonElement).focus();
}

function openLogin(message: string | null): void {
  dashboard = null;
  showOnly("login");
  login.open(message);
}

async function boot(): Promise<void> {
  const result = await api.session();
  if (result.ok) return openDashboard(result.value);
  if (result.status === 401) return openLogin(null);
  say(
    byId("boot-status", HTMLElement),
    `The console is not available (${result.error}). Reload the page to retry.`,
  );
}

void boot();

import { z } from "zod";
import type { SessionInfo } from "../../shared/api.js";
import { ApiClient } from "./ApiClient.js";
import { byId, say, show } from "./dom.js";
import { pageOf, Shell } from "./Shell.js";
import { LoginView } from "./views/LoginView.js";

// The console's CSP has no 'unsafe-eval': tell zod not to try compiling its parsers with new Function.
z.config({ jitless: true });

/**
 * The page's entry: ask the server whether this browser already has a session (GET /api/session), then
 * show the console (200) or the login form (401), and switch between the two at login and logout.
 */
const api = new ApiClient();
const views = {
  boot: byId("boot", HTMLElement),
  login: byId("login-view", HTMLElement),
};
let shell: Shell | null = null;
const login = new LoginView(api, openConsole);

function showOnly(name: keyof typeof views | null): void {
  for (const [key, el] of Object.entries(views)) show(el, key === name);
}

function openConsole(session: SessionInfo): void {
  shell?.stop();
  showOnly(null);
  shell = new Shell(api, session, openLogin);
  shell.start(pageOf(window.location.pathname));
  if (pageOf(window.location.pathname) === "dashboard") byId("start", HTMLButtonElement).focus();
}

function openLogin(message: string | null): void {
  shell = null;
  showOnly("login");
  login.open(message);
}

async function boot(): Promise<void> {
  const result = await api.session();
  if (result.ok) return openConsole(result.value);
  if (result.status === 401) return openLogin(null);
  say(
    byId("boot-status", HTMLElement),
    `The console is not available (${result.error}). Reload the page to retry.`,
  );
}

void boot();

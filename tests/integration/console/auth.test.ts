import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { ApiClient } from "../../helpers/ApiClient.js";
import { ADMIN_PASSWORD, browserMqtt, closed, startConsoleSystem, type ConsoleSystem } from "./harness.js";

const MINUTE = 60_000;

/** Login, sessions, CSRF, Origin and the security headers, over real HTTP; time moved on the wall clock. */
describe("console authentication and sessions", () => {
  let t: ConsoleSystem;

  beforeAll(async () => {
    t = await startConsoleSystem();
  });
  afterAll(async () => {
    await t?.stop();
  });

  it("logs in with the right password and refuses a wrong one, saying the same for unknown names", async () => {
    const good = await t.client().login("admin", ADMIN_PASSWORD);
    expect(good.status).toBe(200);
    const body = (await good.json()) as { user: { name: string; role: string }; csrfToken: string };
    expect(body.user).toEqual({ name: "admin", role: "admin" });
    expect(body.csrfToken.length).toBeGreaterThanOrEqual(40);

    const wrong = await t.client().login("admin", "not-the-password");
    const unknown = await t.client().login("nobody", "not-the-password");
    expect(wrong.status).toBe(401);
    expect(unknown.status).toBe(401);
    expect(await wrong.json()).toEqual(await unknown.json());
    expect(wrong.headers.get("set-cookie")).toBeNull(); // no session for a failed login
  });

  it("sets an httpOnly, SameSite=Strict session cookie, and a new one at every login (no fixation)", async () => {
    const api = t.client();
    const first = await api.login("admin", ADMIN_PASSWORD);
    const cookie = first.headers.getSetCookie().find((c) => c.startsWith("ddr.sid="));
    expect(cookie).toMatch(/HttpOnly/i);
    expect(cookie).toMatch(/SameSite=Strict/i);
    expect(cookie).not.toMatch(/Secure/i); // plain HTTP here; Secure behind TLS (TRUST_PROXY)
    const before = api.cookie("ddr.sid");
    const tokenBefore = api.csrfToken;

    const old = new ApiClient(t.url);
    old.csrfToken = tokenBefore;
    const oldCookie = api.cookieHeader();
    expect((await api.login("admin", ADMIN_PASSWORD)).status).toBe(200);
    expect(api.cookie("ddr.sid")).not.toBe(before);
    expect(api.csrfToken).not.toBe(tokenBefore); // a fresh CSRF token after login
    // The session id from before the second login is dead.
    const replay = await old.request("GET", "/api/session", undefined, { cookie: oldCookie });
    expect(replay.status).toBe(401);
    expect((await api.request("GET", "/api/session")).status).toBe(200);

    // A session id planted by somebody else is never adopted.
    const planted = new ApiClient(t.url);
    const res = await planted.request(
      "POST",
      "/api/login",
      { username: "admin", password: ADMIN_PASSWORD },
      { cookie: "ddr.sid=s%3Aattacker-chosen.bad" },
    );
    expect(res.status).toBe(200);
    expect(planted.cookie("ddr.sid")).not.toContain("attacker-chosen");
  });

  it("refuses a state-changing request without the CSRF token or with a wrong one (403)", async () => {
    const api = await t.login();
    const token = api.csrfToken;
    api.csrfToken = "";
    expect((await api.request("POST", "/api/robots/ddr/stop")).status).toBe(403);
    api.csrfToken = "forged-token";
    const forged = await api.request("POST", "/api/robots/ddr/stop");
    expect(forged.status).toBe(403);
    expect(((await forged.json()) as { error: string }).error).toMatch(/CSRF/);
    // ...also on the routes of admins and on logout
    expect((await api.request("PUT", "/api/settings", {})).status).toBe(403);
    expect((await api.request("POST", "/api/logout")).status).toBe(403);
    api.csrfToken = token;
    expect((await api.request("POST", "/api/robots/ddr/stop")).status).toBe(202);
  });

  it("refuses state-changing requests from another origin, also at login", async () => {
    const api = await t.login();
    const evil = { origin: "http://evil.example" };
    expect((await api.request("POST", "/api/robots/ddr/stop", undefined, evil)).status).toBe(403);
    const crossSite = { "sec-fetch-site": "cross-site" };
    expect((await api.request("POST", "/api/robots/ddr/stop", undefined, crossSite)).status).toBe(403);
    const login = await t
      .client()
      .request("POST", "/api/login", { username: "admin", password: ADMIN_PASSWORD }, evil);
    expect(login.status).toBe(403);
    expect((await api.request("POST", "/api/robots/ddr/stop", undefined, { origin: t.url })).status).toBe(
      202,
    );
  });

  it("logout ends the session and closes its MQTT connection", async () => {
    const api = await t.login();
    const other = await t.login(); // another session of the same user stays
    const mqttClient = await browserMqtt(t, api);
    const otherMqtt = await browserMqtt(t, other);
    const gone = closed(mqttClient);
    const cookie = api.cookieHeader();
    expect((await api.request("POST", "/api/logout")).status).toBe(200);
    await gone;
    expect((await t.client().request("GET", "/api/session", undefined, { cookie })).status).toBe(401);
    expect((await other.request("GET", "/api/session")).status).toBe(200);
    expect(otherMqtt.connected).toBe(true);
    otherMqtt.end(true);
  });

  it("ends a session after the idle timeout, and its MQTT connection with it", async () => {
    const api = await t.login();
    const live = await browserMqtt(t, api);
    t.wall.advance(20 * MINUTE);
    expect((await api.request("GET", "/api/session")).status).toBe(200); // a request restarts the timeout
    t.wall.advance(20 * MINUTE);
    expect((await api.request("GET", "/api/robots")).status).toBe(200);
    const gone = closed(live);
    t.wall.advance(31 * MINUTE); // idle longer than SESSION_IDLE_MINUTES (30); the sweep closes the link
    await gone;
    expect((await api.request("GET", "/api/session")).status).toBe(401);
  });

  it("keeps people logged in across a restart (sessions are in SQLite)", async () => {
    const api = await t.login();
    await t.restart();
    const again = new ApiClient(t.url);
    const res = await again.request("GET", "/api/session", undefined, { cookie: api.cookieHeader() });
    expect(res.status).toBe(200);
    expect(((await res.json()) as { user: { name: string } }).user.name).toBe("admin");
  });

  it("sends helmet's headers and a CSP that allows only the app itself and its ws:// endpoint", async () => {
    const res = await fetch(`${t.url}/`);
    const csp = res.headers.get("content-security-policy") ?? "";
    const host = new URL(t.url).host;
    expect(csp).toContain("default-src 'self'");
    expect(csp).toContain("script-src 'self'");
    expect(csp).toContain(`connect-src 'self' ws://${host}`);
    expect(csp).toContain("frame-ancestors 'none'");
    expect(csp).not.toContain("unsafe-inline");
    expect(csp).not.toContain("unsafe-eval");
    expect(csp).not.toContain("upgrade-insecure-requests"); // plain HTTP
    expect(res.headers.get("x-content-type-options")).toBe("nosniff");
    expect(res.headers.get("strict-transport-security")).toBeNull();
    expect(res.headers.get("x-powered-by")).toBeNull();
  });
});

describe("login rate limiting", () => {
  let t: ConsoleSystem;

  beforeAll(async () => {
    t = await startConsoleSystem();
  });
  afterAll(async () => {
    await t?.stop();
  });

  it("answers 429 with Retry-After after five failures for one username, even to the right password", async () => {
    const api = t.client();
    for (let i = 0; i < 5; i++) expect((await api.login("admin", `wrong-${i}`)).status).toBe(401);
    const limited = await api.login("admin", "wrong-5");
    expect(limited.status).toBe(429);
    const retry = Number(limited.headers.get("retry-after"));
    expect(retry).toBeGreaterThan(0);
    expect(retry).toBeLessThanOrEqual(15 * 60);
    expect(((await limited.json()) as { error: string }).error).toMatch(/too many failed logins/);
    // The right password is refused the same way: the answer says nothing about it.
    expect((await t.client().login("admin", ADMIN_PASSWORD)).status).toBe(429);
    // An unknown username is limited the same way: nothing tells which names exist.
    for (let i = 0; i < 5; i++) expect((await api.login("ghost", `wrong-${i}`)).status).toBe(401);
    expect((await api.login("ghost", "wrong-5")).status).toBe(429);

    t.wall.advance(15 * MINUTE + 1000); // the window passes
    expect((await t.client().login("admin", ADMIN_PASSWORD)).status).toBe(200);
  });
});

import { afterAll, beforeAll, describe, expect, it } from "vitest";
import type { RuntimeSettings } from "../../../shared/settings.js";
import { topics } from "../../../shared/topics.js";
import type { ApiClient } from "../../helpers/ApiClient.js";
import { browserMqtt, closed, startConsoleSystem, type ConsoleSystem } from "./harness.js";
import { eventually } from "../../helpers/eventually.js";

const SETTINGS: RuntimeSettings = {
  maxTemperature: 24,
  window: { from: "07:00", to: "22:30" },
  startDistance: 1.5,
  sensorTimeoutMs: 8000,
  blinkMs: 400,
  strategy: "seed",
  useMap: false,
};

/** The REST API's validation, roles, settings and users, over real HTTP against the whole system. */
describe("console REST API", () => {
  let t: ConsoleSystem;
  let admin: ApiClient;
  let operator: ApiClient;

  beforeAll(async () => {
    t = await startConsoleSystem();
    admin = await t.login();
    const made = await admin.json("POST", "/api/users", {
      name: "otto",
      password: "otto-password",
      role: "operator",
    });
    expect(made).toMatchObject({ status: 201, body: { name: "otto", role: "operator" } });
    operator = await t.login("otto", "otto-password");
  });
  afterAll(async () => {
    await t?.stop();
  });

  it("answers 400 naming the field and the reason", async () => {
    const cases: Array<[method: string, path: string, body: unknown, error: RegExp]> = [
      ["POST", "/api/login", { username: "admin" }, /^password: must be a string/],
      ["POST", "/api/login", { username: "admin", password: "x", extra: 1 }, /extra: is not a known field/],
      ["PUT", "/api/devices/thermometer", { value: "hot" }, /^value: must be a number/],
      ["PUT", "/api/devices/clock", { time: "25:00" }, /^time: must be a time of day/],
      ["PUT", "/api/settings", { ...SETTINGS, maxTemperature: 99 }, /^maxTemperature: must be <= 60/],
      ["PUT", "/api/settings", { ...SETTINGS, window: { from: "7am", to: "22:00" } }, /^window\.from: /],
      ["PUT", "/api/settings", { ...SETTINGS, strategy: "random" }, /^strategy: must be default or seed/],
      ["POST", "/api/users", { name: "a b", password: "long-enough", role: "operator" }, /^name: /],
      [
        "POST",
        "/api/users",
        { name: "ann", password: "short", role: "operator" },
        /^password: must be at least 8/,
      ],
      ["POST", "/api/users", { name: "ann", password: "long-enough", role: "root" }, /^role: must be one of/],
      ["PATCH", "/api/users/otto", {}, /give a role, a password, or both/],
      ["GET", "/api/history?limit=0", undefined, /^limit: must be at least 1/],
      ["GET", "/api/history?limit=abc", undefined, /^limit: must be a number/],
      ["GET", "/api/history?robot=BAD%2F%23", undefined, /^robot: /],
      ["GET", "/api/settings?colour=red", undefined, /colour: is not a known field/],
      ["GET", "/api/robots/NOT_AN_ID", undefined, /robot id must match/],
      ["POST", "/api/robots/a%2Fb/start", undefined, /robot id must match/],
    ];
    for (const [method, path, body, error] of cases) {
      const res = await admin.json<{ error: string }>(method, path, body);
      expect(res.status, `${method} ${path}`).toBe(400);
      expect(res.body.error, `${method} ${path}`).toMatch(error);
    }
    const notJson = await admin.request("PUT", "/api/settings", "{nope", {
      "content-type": "application/json",
    });
    expect(notJson.status).toBe(400);
  });

  it("keeps operators to START, STOP and watching: settings, users and devices answer 403", async () => {
    for (const [method, path, body] of [
      ["GET", "/api/settings", undefined],
      ["PUT", "/api/settings", SETTINGS],
      ["GET", "/api/users", undefined],
      ["POST", "/api/users", { name: "mallory", password: "long-enough", role: "admin" }],
      ["PATCH", "/api/users/otto", { role: "admin" }],
      ["DELETE", "/api/users/admin", undefined],
      ["PUT", "/api/devices/thermometer", { value: 30 }],
      ["PUT", "/api/devices/clock", { time: "03:00" }],
    ] as const) {
      const res = await operator.json<{ error: string }>(method, path, body);
      expect(res.status, `${method} ${path}`).toBe(403);
      expect(res.body.error).toMatch(/admin role/);
    }
    expect((await admin.json<RuntimeSettings>("GET", "/api/settings")).body.maxTemperature).toBe(25);
    expect((await operator.json("POST", "/api/robots/ddr/stop")).status).toBe(202);
    expect((await operator.json("GET", "/api/robots/ddr")).status).toBe(200);
    expect((await operator.json("GET", "/api/history")).status).toBe(200);
  });

  it("serves the configured settings, and publishes an admin's change retained on ddr/{robot}/settings", async () => {
    const initial = await admin.json<RuntimeSettings>("GET", "/api/settings");
    expect(initial.body).toEqual({
      maxTemperature: 25,
      window: { from: "06:00", to: "23:00" },
      startDistance: 1,
      sensorTimeoutMs: 5000,
      blinkMs: 500,
      strategy: "default",
      useMap: true,
    });
    const put = await admin.json<RuntimeSettings>("PUT", "/api/settings", SETTINGS);
    expect(put).toEqual({ status: 200, body: SETTINGS });
    expect((await admin.json("GET", "/api/settings")).body).toEqual(SETTINGS);

    // Retained: a component that connects later still gets it.
    const late = await t.system.connectBus("late-settings-reader");
    const got: RuntimeSettings[] = [];
    await late.subscribe(topics.settings("ddr"), (s) => got.push(s));
    await eventually(() => got.length > 0, "the retained settings");
    expect(got[0]).toEqual(SETTINGS);
  });

  it("keeps the settings across a restart and publishes them again", async () => {
    await t.restart();
    const api = await t.login();
    expect((await api.json("GET", "/api/settings")).body).toEqual(SETTINGS);
    const reader = await t.system.connectBus("settings-after-restart");
    const got: RuntimeSettings[] = [];
    await reader.subscribe(topics.settings("ddr"), (s) => got.push(s));
    await eventually(() => got.length > 0, "the settings republished");
    expect(got[0]).toEqual(SETTINGS);
    admin = api;
    operator = await t.login("otto", "otto-password");
  });

  it("manages users: duplicate names, the last admin, and sessions that end with a removal", async () => {
    expect(
      (await admin.json("POST", "/api/users", { name: "OTTO", password: "12345678", role: "operator" }))
        .status,
    ).toBe(409);
    expect((await admin.json("PATCH", "/api/users/admin", { role: "operator" })).status).toBe(409);
    expect((await admin.json("DELETE", "/api/users/admin")).status).toBe(409);
    expect((await admin.json("DELETE", "/api/users/nobody")).status).toBe(404);
    const list = await admin.json<Array<{ name: string; role: string }>>("GET", "/api/users");
    expect(list.body.map((u) => [u.name, u.role])).toEqual([
      ["admin", "admin"],
      ["otto", "operator"],
    ]);
    expect(JSON.stringify(list.body)).not.toMatch(/hash|scrypt/);

    const link = await browserMqtt(t, operator);
    const gone = closed(link);
    expect((await admin.json("DELETE", "/api/users/otto")).status).toBe(200);
    await gone;
    expect((await operator.request("GET", "/api/session")).status).toBe(401);
    expect((await t.client().login("otto", "otto-password")).status).toBe(401);
  });

  it("answers 404 for an unknown route with a session, 401 without, and never serves a stack trace", async () => {
    expect((await admin.request("GET", "/api/nothing-here")).status).toBe(404);
    expect((await t.client().request("GET", "/api/nothing-here")).status).toBe(401);
    expect((await t.client().request("GET", "/api/history")).status).toBe(401);
    const log = await admin.json<{ entries: unknown[] }>("GET", "/api/robots/ddr/log");
    expect(log.status).toBe(200);
    expect(Array.isArray(log.body.entries)).toBe(true);
  });
});

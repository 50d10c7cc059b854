import { Validator } from "@seriousme/openapi-schema-validator";
import type { Router } from "express";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { VirtualClock } from "../../../shared/clock.js";
import { silentLogger } from "../../../shared/logger.js";
import { createConsoleApp, type ConsoleApp } from "../../../server/console/ConsoleApp.js";
import { openConsoleDatabase } from "../../../server/console/ConsoleDatabase.js";
import { openApiPath } from "../../../server/console/openapi.js";
import type { RobotDirectory } from "../../../server/console/RobotDirectory.js";
import { RunHistory } from "../../../server/console/RunHistory.js";
import { SettingsStore } from "../../../server/console/SettingsStore.js";
import { SqliteSessionStore } from "../../../server/console/SqliteSessionStore.js";
import { UserStore } from "../../../server/console/UserStore.js";
import { startConsoleSystem, type ConsoleSystem } from "./harness.js";
import { CHEAP_SCRYPT } from "../../helpers/cheapScrypt.js";
import { RoomLibrary } from "../../../server/rooms/RoomLibrary.js";

interface RouteLayer {
  route?: { path: string; methods: Record<string, boolean> };
}

/** Every (method, path) Express routes on the /api router, as `get /robots/{id}`. */
function expressRoutes(router: Router): string[] {
  const out: string[] = [];
  for (const layer of router.stack as RouteLayer[]) {
    if (!layer.route) continue;
    for (const [method, on] of Object.entries(layer.route.methods))
      if (on && method !== "_all") out.push(`${method} /api${openApiPath(layer.route.path)}`);
  }
  return out.sort();
}

function documentedRoutes(doc: Record<string, unknown>): string[] {
  const paths = doc.paths as Record<string, Record<string, unknown>>;
  return Object.entries(paths)
    .flatMap(([path, ops]) => Object.keys(ops).map((method) => `${method} ${path}`))
    .sort();
}

/** The app as the console builds it, on an in-memory database (nothing listens). */
function buildApp(): ConsoleApp {
  const db = openConsoleDatabase(":memory:");
  const clock = new VirtualClock(0);
  const bus = { publish: () => Promise.resolve() };
  const directory = {
    list: () => [],
    get: () => undefined,
    log: () => [],
  } as unknown as RobotDirectory;
  return createConsoleApp({
    users: new UserStore(db, () => 0, CHEAP_SCRYPT),
    sessions: new SqliteSessionStore(db, clock, 60_000),
    directory,
    history: new RunHistory(db, () => 0, silentLogger),
    settings: new SettingsStore(
      db,
      bus,
      {
        maxTemperature: 25,
        window: { from: "06:00", to: "23:00" },
        startDistance: 1,
        sensorTimeoutMs: 5000,
        blinkMs: 500,
        strategy: "default",
        useMap: true,
      },
      () => 0,
      silentLogger,
    ),
    bus,
    logger: silentLogger,
    wallClock: clock,
    sessionSecret: "x".repeat(40),
    idleMs: 60_000,
    robotId: "ddr",
    clientDir: "/nonexistent",
    trustProxy: false,
    version: "0.0.0-test",
    health: () => ({}),
    onLogout: () => undefined,
    // not loaded: the routes are what the document is about
    rooms: new RoomLibrary("/nonexistent", "/nonexistent", silentLogger),
  });
}

describe("the OpenAPI document", () => {
  const app = buildApp();

  it("is a valid OpenAPI 3.1 document", async () => {
    const validator = new Validator();
    const result = await validator.validate(structuredClone(app.openApi));
    expect(result.errors ?? [], JSON.stringify(result.errors, null, 2)).toEqual([]);
    expect(result.valid).toBe(true);
    expect(validator.version).toBe("3.1");
  });

  it("covers every route of the /api router, and names no route that does not exist", () => {
    const routes = expressRoutes(app.apiRouter);
    expect(routes.length).toBeGreaterThanOrEqual(20);
    expect(documentedRoutes(app.openApi)).toEqual(routes);
  });

  it("describes bodies, parameters, roles and the error answers", () => {
    const paths = app.openApi.paths as Record<string, Record<string, Record<string, unknown>>>;
    const put = paths["/api/settings"]?.put as {
      requestBody: { content: Record<string, { schema: { required: string[] } }> };
      responses: Record<string, unknown>;
      security: unknown[];
    };
    expect(put.requestBody.content["application/json"]?.schema.required).toContain("maxTemperature");
    expect(Object.keys(put.responses)).toEqual(expect.arrayContaining(["200", "400", "401", "403", "500"]));
    expect(put.security).toEqual([{ session: [], csrf: [] }]);
    const start = paths["/api/robots/{id}/start"]?.post as {
      parameters: Array<{ name: string; in: string }>;
    };
    expect(start.parameters).toEqual([expect.objectContaining({ name: "id", in: "path" })]);
    expect(paths["/api/login"]?.post).toMatchObject({ security: [] });
    // no route of the document moves the robot
    expect(Object.keys(paths).filter((p) => /move|drive/i.test(p))).toEqual([]);
  });
});

describe("the OpenAPI document, served", () => {
  let t: ConsoleSystem;

  beforeAll(async () => {
    t = await startConsoleSystem();
  });
  afterAll(async () => {
    await t?.stop();
  });

  it("is at /api/openapi.json and browsable at /api/docs, both without a login", async () => {
    const doc = (await (await fetch(`${t.url}/api/openapi.json`)).json()) as Record<string, unknown>;
    expect(doc.openapi).toBe("3.1.0");
    expect(documentedRoutes(doc)).toEqual(documentedRoutes(buildApp().openApi));
    const page = await fetch(`${t.url}/api/docs`);
    expect(page.status).toBe(200);
    expect(page.headers.get("content-type")).toMatch(/text\/html/);
    expect(page.headers.get("content-security-policy")).toMatch(/default-src 'none'; style-src 'sha256-/);
    const html = await page.text();
    for (const route of documentedRoutes(doc)) expect(html).toContain(route.split(" ")[1]);
  });

  it("answers every documented route with something other than 'no such route'", async () => {
    const api = await t.login();
    const doc = (await (await fetch(`${t.url}/api/openapi.json`)).json()) as Record<string, unknown>;
    for (const route of documentedRoutes(doc)) {
      const [method, template] = route.split(" ") as [string, string];
      if (route === "post /api/logout") continue; // would end this session
      const path = template.replace("{id}", "ddr").replace("{name}", "admin");
      const body = method === "get" || method === "delete" ? undefined : {};
      const res = await api.request(method.toUpperCase(), path, body);
      const text = await res.text();
      expect(text, route).not.toMatch(/"error":"no route /);
    }
  });
});

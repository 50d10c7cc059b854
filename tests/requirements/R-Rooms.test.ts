import { existsSync } from "node:fs";
import { mkdir, mkdtemp, readdir, readFile, rm, writeFile } from "node:fs/promises";
import os from "node:os";
import path from "node:path";
import { describe, expect, it, onTestFinished } from "vitest";
import { countCleaned, reachableTiles } from "../../server/tools/groundTruth.js";
import { parseScene } from "../../shared/scene.js";
import { parseRoom } from "../../sim/parseRoom.js";
import type { RobotState } from "../../shared/state.js";
import { ApiClient } from "../helpers/ApiClient.js";
import {
  LogLines,
  publicScene,
  startRequirementSystem,
  systemPerTest,
  type RequirementSystem,
} from "./support.js";

/** A 6×6 room with a table and a cat going back and forth, the robot in the top-left corner facing south. */
const SIX = {
  name: "my-six",
  room: { cols: 6, rows: 6 },
  robot: { col: 0, row: 0, facing: "s" },
  staticObstacles: [{ name: "table", x: 2, y: 2, w: 1.5, h: 1 }],
  movingObstacles: [
    {
      name: "cat",
      w: 0.8,
      h: 0.8,
      speed: 0.5,
      path: [
        { x: 4.1, y: 0.1 },
        { x: 4.1, y: 4.1 },
      ],
    },
  ],
};

/**
 * The room library: admins add rooms (validated, saved under DATA_DIR), switch a robot to one while it is
 * idle (the sim, the cleaner's room, start and end follow at once), each room keeps its own map.
 */
describe("rooms: a library the user owns", () => {
  const boot = systemPerTest();
  const api = (s: RequirementSystem) => s.t.api;
  const roomFiles = async (s: RequirementSystem) => {
    const dir = path.join(s.t.system.config.dataDir, "rooms");
    return existsSync(dir) ? (await readdir(dir)).filter((f) => f.endsWith(".json")) : [];
  };

  it("refuses a bad room naming the field and why, and writes nothing", async () => {
    const sys = await boot({ scene: publicScene("fixed-8x8") });
    const bad = (body: unknown) => api(sys).json<{ error: string }>("POST", "/api/rooms", body);
    const widthless = {
      ...SIX,
      staticObstacles: [
        { name: "a", x: 1, y: 1, w: 1, h: 1 },
        SIX.staticObstacles[0],
        { name: "b", x: 1, y: 4, w: 0, h: 1 },
      ],
    };
    expect(await bad(widthless)).toEqual({
      status: 400,
      body: { error: "scene: staticObstacles[2].w: must be > 0" },
    });
    const twice = {
      ...SIX,
      staticObstacles: [{ name: "table", x: 1, y: 4, w: 1, h: 1 }, ...SIX.staticObstacles],
    };
    expect((await bad(twice)).body.error).toMatch(
      /^scene: staticObstacles\[1\]\.name: "table" is already the name of staticObstacles\[0\]$/,
    );
    const walledIn = { ...SIX, staticObstacles: [{ name: "wall", x: 0, y: 3, w: 6, h: 1 }] };
    expect((await bad(walledIn)).body.error).toBe(
      "scene: end: the end-point (5,5) cannot be reached from the start",
    );
    const outside = { ...SIX, staticObstacles: [{ name: "sofa", x: 5, y: 5, w: 2, h: 1 }] };
    expect((await bad(outside)).body.error).toBe("scene: staticObstacles[0]: must lie inside the 6×6 room");
    expect((await bad({ ...SIX, name: "Not An Id" })).status).toBe(400);
    expect((await bad({ legacy: "floor = {", name: "old" })).status).toBe(400);
    expect(await roomFiles(sys)).toEqual([]);
    // built-in rooms cannot be changed or deleted
    expect((await api(sys).json("PUT", "/api/rooms/empty-8x8", { ...SIX, name: "empty-8x8" })).status).toBe(
      409,
    );
    expect((await api(sys).json("DELETE", "/api/rooms/empty-8x8")).status).toBe(409);
  });

  it("saves a room, switches the robot to it while idle (at once), cleans it, and each room keeps its own map", async () => {
    const sys = await boot({ scene: publicScene("fixed-8x8") });
    await sys.ready();
    expect(await api(sys).json("POST", "/api/rooms", SIX)).toEqual({ status: 201, body: { id: "my-six" } });
    expect(await roomFiles(sys)).toEqual(["my-six.json"]);
    const list = await api(sys).json<Array<{ id: string; builtIn: boolean }>>("GET", "/api/rooms");
    expect(list.body).toContainEqual({ id: "my-six", name: "my-six", cols: 6, rows: 6, builtIn: false });
    expect(list.body).toContainEqual({ id: "empty-8x8", name: "empty-8x8", cols: 8, rows: 8, builtIn: true });
    expect((await api(sys).json("GET", "/api/rooms/my-six")).body).toEqual(parseScene(SIX));

    const first = await sys.runToEnd(); // fixed-8x8, its map saved
    expect(first.phase).toBe("done");
    const switched = await api(sys).json<RobotState>("PUT", "/api/robots/ddr/room", { room: "my-six" });
    expect(switched.status, JSON.stringify(switched.body)).toBe(200);
    expect(switched.body).toMatchObject({
      room: "my-six",
      phase: "idle",
      pose: { col: 0, row: 0, facing: "s" },
      end: { col: 5, row: 5 },
    });
    expect(switched.body.map).toHaveLength(6);
    expect(sys.world().scene.name).toBe("my-six");
    await sys.t.runUntil(() => sys.now()?.conditions.sonar1 === 0.5, { what: "sonar1 in the new room" });

    const end = await sys.runToEnd();
    expect(end.phase, end.message ?? "").toBe("done");
    const scene = parseScene(SIX);
    const reach = reachableTiles(scene);
    expect(countCleaned(reach.rows, sys.world().visitedGrid())).toBe(reach.count);
    expect(existsSync(path.join(sys.t.mapsDir, "my-six.json"))).toBe(true);
    expect(existsSync(path.join(sys.t.mapsDir, "fixed-8x8.json"))).toBe(true);

    // in use: not deleted; after forgetting its map, the map file is gone
    expect((await api(sys).json("DELETE", "/api/rooms/my-six")).status).toBe(409);
    expect((await api(sys).request("DELETE", "/api/maps/my-six")).status).toBe(204);
    expect(existsSync(path.join(sys.t.mapsDir, "my-six.json"))).toBe(false);
    expect(existsSync(path.join(sys.t.mapsDir, "fixed-8x8.json"))).toBe(true);
  }, 240_000);

  it("refuses a switch while cleaning (409) and an unknown room (404); operators get 403 on every admin route", async () => {
    const sys = await boot({ scene: publicScene("fixed-8x8") });
    await sys.ready();
    expect((await api(sys).json("POST", "/api/rooms", SIX)).status).toBe(201);
    expect((await api(sys).json("PUT", "/api/robots/ddr/room", { room: "nowhere" })).status).toBe(404);
    expect((await sys.command("start")).status).toBe(202);
    await sys.untilPhase("cleaning");
    const refused = await api(sys).json("PUT", "/api/robots/ddr/room", { room: "my-six" });
    expect(refused).toEqual({ status: 409, body: { error: "the robot is cleaning: press STOP first" } });
    expect(sys.world().scene.name).toBe("fixed-8x8");

    const operator = { name: "olga", password: "operator-pass-1", role: "operator" };
    expect((await api(sys).json("POST", "/api/users", operator)).status).toBe(201);
    const olga = new ApiClient(sys.t.system.url);
    expect((await olga.login("olga", "operator-pass-1")).status).toBe(200);
    for (const [method, url, body] of [
      ["POST", "/api/rooms", { ...SIX, name: "olgas" }],
      ["PUT", "/api/rooms/my-six", SIX],
      ["DELETE", "/api/rooms/my-six", undefined],
      ["PUT", "/api/robots/ddr/room", { room: "my-six" }],
      ["DELETE", "/api/maps/my-six", undefined],
    ] as const)
      expect((await olga.json(method, url, body)).status, `${method} ${url}`).toBe(403);
    expect((await olga.json("GET", "/api/rooms")).status).toBe(200);
  });

  it("skips a corrupt room file at boot with one warning naming it; the others load", async () => {
    const logger = new LogLines();
    const dataDir = await mkdtemp(path.join(os.tmpdir(), "ddr-rooms-"));
    onTestFinished(() => rm(dataDir, { recursive: true, force: true }));
    await mkdir(path.join(dataDir, "rooms"), { recursive: true });
    await writeFile(path.join(dataDir, "rooms", "broken.json"), '{"name":"broken","room":{');
    await writeFile(path.join(dataDir, "rooms", "my-six.json"), JSON.stringify(SIX));
    const sys = await boot({ scene: publicScene("fixed-8x8"), dataDir }, { logger });
    const warnings = logger.lines.filter((l) => l.msg.includes("broken.json"));
    expect(warnings).toHaveLength(1);
    expect(warnings[0]?.msg).toMatch(/^room file skipped: broken\.json: not valid JSON/);
    const list = await api(sys).json<Array<{ id: string }>>("GET", "/api/rooms");
    expect(list.body.map((r) => r.id)).toContain("my-six");
    expect(list.body.map((r) => r.id)).not.toContain("broken");
  });
});

describe("rooms: what outlives a restart, the 2018 import, a physical robot, every bad input", () => {
  const boot = systemPerTest();
  const LEGACY = "sim/scenes/legacy/example-2018.js";

  it("the room a robot runs survives a restart (DATA_DIR), whatever SCENE says", async () => {
    const dataDir = await mkdtemp(path.join(os.tmpdir(), "ddr-rooms-restart-"));
    onTestFinished(() => rm(dataDir, { recursive: true, force: true }));
    const first = await startRequirementSystem({ scene: publicScene("fixed-8x8"), dataDir });
    try {
      await first.ready();
      expect((await first.t.api.json("POST", "/api/rooms", SIX)).status).toBe(201);
      expect((await first.t.api.json("PUT", "/api/robots/ddr/room", { room: "my-six" })).status).toBe(200);
    } finally {
      await first.t.stop();
    }
    const again = await boot({ scene: publicScene("fixed-8x8"), dataDir });
    await again.ready();
    expect(again.world().scene.name).toBe("my-six");
    expect(again.now()).toMatchObject({ room: "my-six", end: { col: 5, row: 5 } });
    expect(again.now()?.map).toHaveLength(6);
  });

  it("imports a 2018 sceneConfig.js with a start distance, converted on the server", async () => {
    const sys = await boot({ scene: publicScene("fixed-8x8") });
    const legacy = await readFile(path.resolve(LEGACY), "utf8");
    const tooShort = await sys.t.api.json<{ error: string }>("POST", "/api/rooms", {
      legacy,
      name: "old-room",
      startDistance: 0.5,
    });
    expect(tooShort.status).toBe(400);
    expect(tooShort.body.error).toMatch(
      /^startDistance: sonar1 sees the start .* so START would be refused at 0\.5$/,
    );
    const made = await sys.t.api.json("POST", "/api/rooms", { legacy, name: "old-room", startDistance: 5 });
    expect(made).toEqual({ status: 201, body: { id: "old-room" } });
    const scene = await sys.t.api.json<{ name: string; sonars: Array<{ legacyName?: string }> }>(
      "GET",
      "/api/rooms/old-room",
    );
    expect(scene.status).toBe(200);
    expect(scene.body.name).toBe("old-room");
    // it is a room a robot can clean: the server's own check passes on what it saved
    expect(() => parseRoom(scene.body)).not.toThrow();
    expect(scene.body.sonars.some((s) => s.legacyName !== undefined)).toBe(true);
  });

  it("a physical robot has no simulated room: 409 on a carry-back and on a switch", async () => {
    const sys = await boot({ scene: publicScene("fixed-8x8"), robot: "physical" });
    const carry = await sys.t.api.json<{ error: string }>("POST", "/api/robots/ddr/room/reset");
    expect(carry).toEqual({
      status: 409,
      body: { error: "a physical robot has no simulated room: carry it to the start point yourself" },
    });
    expect((await sys.t.api.json("PUT", "/api/robots/ddr/room", { room: "empty-8x8" })).status).toBe(409);
  });

  it("every bad input is a 400 naming the field and why, and nothing is written", async () => {
    const sys = await boot({ scene: publicScene("fixed-8x8") });
    const dir = path.join(sys.t.system.config.dataDir, "rooms");
    const before = existsSync(dir) ? await readdir(dir) : [];
    const cases: Array<[string, string, unknown, RegExp]> = [
      ["POST", "/api/rooms", { ...SIX, name: "Not An Id" }, /^scene: name: must be 1-40 lowercase letters/],
      ["POST", "/api/rooms", { ...SIX, room: { cols: 1, rows: 6 } }, /^scene: room\.cols: must be >= 2$/],
      [
        "POST",
        "/api/rooms",
        { ...SIX, robot: { col: 9, row: 0, facing: "s" } },
        /^scene: robot: must be inside the 6×6 room$/,
      ],
      [
        "POST",
        "/api/rooms",
        { ...SIX, robot: { col: 0, row: 0, facing: "up" } },
        /^scene: robot\.facing: must be one of n, e, s, w$/,
      ],
      [
        "POST",
        "/api/rooms",
        { ...SIX, staticObstacles: [{ name: "bed", x: 0, y: 0, w: 2, h: 1 }] },
        /^scene: staticObstacles\[0\]: must not cover the robot's starting tile$/,
      ],
      [
        "POST",
        "/api/rooms",
        { ...SIX, movingObstacles: [{ ...SIX.movingObstacles[0], speed: 0 }] },
        /^scene: movingObstacles\[0\]\.speed: must be > 0$/,
      ],
      ["POST", "/api/rooms", { legacy: "floor = {", name: "old" }, /^legacy: /],
      ["POST", "/api/rooms", { legacy: "x", name: "Old Room" }, /^name: must be 1-40 lowercase letters/],
      [
        "POST",
        "/api/rooms",
        { legacy: "x", name: "old", startDistance: "far" },
        /^startDistance: must be a number$/,
      ],
      ["PUT", "/api/robots/ddr/room", { room: "Not An Id" }, /^room: must be a room id$/],
      ["PUT", "/api/robots/ddr/room", {}, /^room: /],
      ["GET", "/api/rooms/NOT_AN_ID", undefined, /^room id must match/],
      ["DELETE", "/api/maps/..%2Fusers", undefined, /^room id must match/],
    ];
    for (const [method, url, body, words] of cases) {
      const reply = await sys.t.api.json<{ error: string }>(method, url, body);
      expect(reply.status, `${method} ${url} ${JSON.stringify(body)}`).toBe(400);
      expect(reply.body.error, `${method} ${url} ${JSON.stringify(body)}`).toMatch(words);
    }
    expect(existsSync(dir) ? await readdir(dir) : []).toEqual(before);
    expect(sys.now()?.room ?? sys.world().scene.name).toBe("fixed-8x8");
  });
});

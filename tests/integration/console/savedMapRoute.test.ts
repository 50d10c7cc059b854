import { mkdir, writeFile } from "node:fs/promises";
import path from "node:path";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import type { ApiClient } from "../../helpers/ApiClient.js";
import { startConsoleSystem, type ConsoleSystem } from "./harness.js";

/** GET /api/maps/{room}: the saved map the dashboard draws before the first START, over real HTTP. */
describe("GET /api/maps/{room}", () => {
  let t: ConsoleSystem;
  let operator: ApiClient;
  const mapFile = (room: string) => path.join(t.system.config.mapsDir, `${room}.json`);

  beforeAll(async () => {
    t = await startConsoleSystem();
    const admin = await t.login();
    const made = await admin.json("POST", "/api/users", {
      name: "olga",
      password: "olga-password",
      role: "operator",
    });
    expect(made.status).toBe(201);
    operator = await t.login("olga", "olga-password");
    await mkdir(t.system.config.mapsDir, { recursive: true });
  });
  afterAll(async () => {
    await t?.stop();
  });

  it("answers the saved map to any logged-in user, 404 when there is none, 401 to nobody", async () => {
    expect(await operator.json("GET", "/api/maps/empty-8x8")).toEqual({
      status: 404,
      body: { error: "room empty-8x8 has no saved map yet" },
    });
    const cells = ["0000000x", ...Array.from({ length: 7 }, () => "00000000")];
    const map = { room: "empty-8x8", cols: 8, rows: 8, cells };
    await writeFile(mapFile("empty-8x8"), JSON.stringify(map));
    expect(await operator.json("GET", "/api/maps/empty-8x8")).toEqual({ status: 200, body: map });
    expect((await t.client().request("GET", "/api/maps/empty-8x8")).status).toBe(401);
  });

  it("says why a file the cleaner would not use is no map (404), and refuses a bad room id (400)", async () => {
    await writeFile(mapFile("broken"), "{ not json");
    expect(await operator.json("GET", "/api/maps/broken")).toEqual({
      status: 404,
      body: { error: "the saved map of broken is not usable: not valid JSON" },
    });
    await writeFile(mapFile("other"), JSON.stringify({ room: "else", cols: 1, rows: 1, cells: ["0"] }));
    expect((await operator.json<{ error: string }>("GET", "/api/maps/other")).body.error).toBe(
      "the saved map of other is not usable: it is the map of else",
    );
    await writeFile(mapFile("wrong"), JSON.stringify({ room: "wrong", cols: 2, rows: 1, cells: ["0q"] }));
    expect((await operator.json<{ error: string }>("GET", "/api/maps/wrong")).body.error).toMatch(
      /^the saved map of wrong is not usable: cells\[0\]: must hold only 0 and x/,
    );
    expect((await operator.json<{ error: string }>("GET", "/api/maps/Bad_Room")).status).toBe(400);
  });
});

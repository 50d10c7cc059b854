import { readFile } from "node:fs/promises";
import path from "node:path";
import { afterEach, describe, expect, it } from "vitest";
import { startTestSystem, TEST_PASSWORD, type TestSystem } from "../helpers/testSystem.js";

/**
 * A whole run through every real component (REST → broker → cleaner → adapter → TCP → sim) on the
 * virtual clock: it ends `done` at the end-point with every reachable tile visited (sim ground truth) and the
 * map saved.
 */
describe("a complete cleaning run", () => {
  let t: TestSystem | undefined;
  afterEach(async () => {
    await t?.stop();
    t = undefined;
  });

  it.each([
    ["sim/scenes/empty-8x8.json", "empty-8x8"],
    ["sim/scenes/furnished-10x10.json", "furnished-10x10"],
  ])("cleans %s to done and saves its map", async (scene, room) => {
    // the lamp is not under test here: it blinks every 5 s, not 500 ms (R-BlinkHue tests that), which spares
    // the run hundreds of lamp messages and Hue requests
    t = await startTestSystem({ scene, blinkMs: 5000 });
    const sys = t;
    expect((await sys.api.login("admin", TEST_PASSWORD)).status).toBe(200);
    await sys.runUntil(() => sys.latest().conditions.sonar1 !== null, { what: "sonar1" });
    expect((await sys.api.json("POST", "/api/robots/ddr/start")).status).toBe(202);
    await sys.runUntil(() => ["done", "stopped"].includes(sys.latest().phase), {
      maxSimMs: 30 * 60_000,
      what: "the end of the run",
    });
    const state = await sys.state();
    expect(state.reason, state.message ?? "").toBeNull();
    expect(state.phase).toBe("done");
    expect(state.pose).toMatchObject(state.end);
    expect(state.progress).toBe(1);

    const world = sys.system.sim?.world;
    if (!world) throw new Error("no sim");
    // Ground truth: every tile not covered by furniture was entered by the robot's centre.
    const visited = world.visitedGrid();
    const saved = JSON.parse(await readFile(path.join(sys.mapsDir, `${room}.json`), "utf8")) as {
      cells: string[];
    };
    expect(saved.cells).toHaveLength(visited.length);
    saved.cells.forEach((row, r) =>
      [...row].forEach((cell, c) => {
        if (cell === "0") expect(visited[r]?.[c], `tile (${c},${r})`).toBe("1");
      }),
    );
    const freeTiles = saved.cells
      .join("")
      .split("")
      .filter((c) => c === "0").length;
    expect(freeTiles).toBeGreaterThan(40);
  });
});

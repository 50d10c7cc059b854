import { existsSync } from "node:fs";
import path from "node:path";
import { afterAll, describe, expect, it } from "vitest";
import { startTestSystem, TEST_PASSWORD, type TestSystem } from "../../helpers/testSystem.js";

/**
 * R-Map: "done" means the map is saved. The cleaner used to set its session to done before it awaited the
 * map save, so any state published meanwhile (the lamp switching off at the end of the run reports its
 * status then) said done while the map was not yet on disk: a page or a second process reading the map at
 * once found none (tests/integration/distributed.test.ts failed on it under load). The race needs the lamp's
 * status to arrive during the save, which an idle machine rarely gives: this checks the contract on every
 * run, and catches the old order when the timing falls that way.
 */
describe("a run's end", () => {
  let t: TestSystem | undefined;
  afterAll(async () => {
    await t?.stop();
  });

  it("is published as done only once the map is on disk", async () => {
    t = await startTestSystem({ scene: "tests/requirements/scenes/chairs-6x6.json", blinkMs: 5000 });
    const sys = t;
    expect((await sys.api.login("admin", TEST_PASSWORD)).status).toBe(200);
    await sys.runUntil(() => sys.latest().conditions.sonar1 !== null, {
      what: "the robot seen at its start",
    });
    expect((await sys.api.json("POST", "/api/robots/ddr/start")).status).toBe(202);
    const mapFile = path.join(sys.mapsDir, "chairs-6x6.json");
    let mapWhenDone: boolean | null = null;
    await sys.runUntil(
      () => {
        if (sys.latest().phase !== "done") return false;
        mapWhenDone = existsSync(mapFile);
        return true;
      },
      { what: "done", maxSimMs: 10 * 60_000 },
    );
    expect(mapWhenDone, "the map file when the state first said done").toBe(true);
  });
});

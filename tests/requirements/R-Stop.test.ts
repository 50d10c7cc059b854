import { existsSync } from "node:fs";
import path from "node:path";
import { describe, expect, it } from "vitest";
import { ApiClient } from "../helpers/ApiClient.js";
import { publicScene, reqScene, systemPerTest } from "./support.js";

/**
 * R-Stop: stop on STOP from the console. The robot halts where it is and stays there (sim ground truth), no
 * move follows the halt, the lamp goes off, and the map of an unfinished run is not saved (R-Map).
 */
describe("R-Stop", () => {
  const boot = systemPerTest();

  it("halts the robot mid-run on STOP, for good, and saves no map", async () => {
    const sys = await boot({ scene: publicScene("empty-8x8") });
    await sys.ready();
    expect((await sys.command("start")).status).toBe(202);
    await sys.untilPhase("cleaning");
    await sys.t.runFor(5000);
    const driven = sys.rec.driving.length;
    expect(driven).toBeGreaterThan(5);

    const stop = await sys.command("stop");
    expect(stop).toEqual({ status: 202, body: { accepted: true } });
    const stopped = await sys.untilPhase("stopped");
    expect(stopped).toMatchObject({ reason: "user", message: "stopped by admin" });
    expect(sys.rec.moves.at(-1)?.move).toBe("h");
    await sys.t.runFor(1000); // a turn already under way ends (2018: rotations cannot be stopped)
    const halted = sys.world().pose();
    expect(sys.world().isMoving()).toBe(false);
    const moves = sys.rec.moves.length;
    await sys.t.runFor(10_000);
    expect(sys.world().pose()).toEqual(halted);
    expect(sys.rec.moves.length).toBe(moves);
    expect(sys.now()).toMatchObject({ phase: "stopped", reason: "user", lamp: "off" });
    expect(sys.truth().cleaned).toBeLessThan(64);
    expect(existsSync(path.join(sys.t.mapsDir, "empty-8x8.json"))).toBe(false);
  });

  it("starts again from where a STOP left the robot part-way between two tiles", async () => {
    // a corridor, its first row in sonar1's beam: START is accepted wherever the robot stopped (START_DISTANCE 10)
    const sys = await boot({ scene: reqScene("corridor-10x2"), startDistance: 10 });
    await sys.ready();
    for (const runMs of [1130, 1020, 1310]) {
      expect((await sys.command("start")).status).toBe(202);
      await sys.untilPhase("cleaning");
      await sys.t.runFor(runMs);
      expect((await sys.command("stop")).status).toBe(202);
      await sys.untilPhase("stopped");
      await sys.t.runFor(1000);
      // the halt caught the robot between two tile centres (the case dead reckoning must follow)
      const { x } = sys.world().pose();
      expect(Math.abs(x - Math.floor(x) - 0.5), `x ${x}`).toBeGreaterThan(0.05);
    }
    const end = await sys.runToEnd();
    expect(end.phase, end.message ?? "").toBe("done");
    expect(sys.rec.collisions, "bumps: the cleaner lost track of where the robot is").toEqual([]);
    expect(sys.world().pose()).toMatchObject({ x: 9.5, y: 1.5, col: 9, row: 1 });
    expect(end.pose).toMatchObject({ col: 9, row: 1 });
  });

  it("ignores a STOP from someone not logged in: the robot cleans on", async () => {
    const sys = await boot({ scene: publicScene("empty-8x8") });
    await sys.ready();
    expect((await sys.command("start")).status).toBe(202);
    await sys.untilPhase("cleaning");
    const stranger = new ApiClient(sys.t.system.url);
    expect((await stranger.request("POST", "/api/robots/ddr/stop")).status).toBe(401);
    const moves = sys.rec.driving.length;
    await sys.t.runFor(3000);
    expect(sys.now()?.phase).toBe("cleaning");
    expect(sys.rec.driving.length).toBeGreaterThan(moves);
  });

  it("answers a STOP when idle and changes nothing", async () => {
    const sys = await boot();
    await sys.ready();
    expect(await sys.command("stop")).toEqual({ status: 202, body: { accepted: true } });
    await sys.t.runFor(2000);
    expect(sys.now()?.phase).toBe("idle");
    expect(sys.rec.moves).toEqual([]);
    expect(sys.world().pose()).toMatchObject({ col: 0, row: 0 });
  });
});

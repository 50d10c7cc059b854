import { existsSync } from "node:fs";
import path from "node:path";
import { afterEach, describe, expect, it } from "vitest";
import {
  fakeDevices,
  reqScene,
  startRequirementSystem,
  WITHOUT_DEVICES,
  type RequirementSystem,
} from "./support.js";

/**
 * R-TimeKo: stop when the clock leaves the time window while cleaning (the window's end is excluded:
 * 06:00–23:00 ends at 23:00:00), and when the clock goes silent. The robot halts (sim ground truth), the
 * lamp goes off, no map is saved. room-12x12 takes well over a minute of sim time to clean.
 */
describe("R-TimeKo", () => {
  let sys: RequirementSystem | undefined;
  afterEach(async () => {
    await sys?.stop();
    sys = undefined;
  });

  const cleaning = async (s: RequirementSystem) => {
    expect((await s.command("start")).status).toBe(202);
    await s.untilPhase("cleaning");
  };

  const haltedForGood = async (s: RequirementSystem) => {
    await s.t.runFor(1000);
    const pose = s.world().pose();
    const moves = s.rec.moves.length;
    await s.t.runFor(5000);
    expect(s.world().pose()).toEqual(pose);
    expect(s.rec.moves.length).toBe(moves);
    expect(s.rec.moves.at(-1)?.move).toBe("h");
    expect(s.now()?.lamp).toBe("off");
    expect(s.truth().cleaned).toBeLessThan(s.truth().reachable.count);
    expect(existsSync(path.join(s.t.mapsDir, `${s.scene.name}.json`))).toBe(false);
  };

  it("stops at 23:00:00, the end of the default window", async () => {
    sys = await startRequirementSystem({ scene: reqScene("room-12x12"), clockStart: "22:59" });
    await sys.ready();
    await cleaning(sys);
    const stopped = await sys.untilPhase(["stopped", "done"], 120_000);
    expect(stopped).toMatchObject({
      reason: "time",
      message: "the time 23:00:00 left the 06:00–23:00 window",
    });
    expect(Math.round(sys.t.clock.now() / 1000)).toBe(60);
    await haltedForGood(sys);
  });

  it("stops when an admin sets the clock outside the window mid-run", async () => {
    sys = await startRequirementSystem({ scene: reqScene("room-12x12") });
    await sys.ready();
    await cleaning(sys);
    await sys.t.runFor(4000);
    expect(await sys.t.api.json("PUT", "/api/devices/clock", { time: "23:30" })).toEqual({
      status: 200,
      body: { time: "23:30:00" },
    });
    const stopped = await sys.untilPhase("stopped", 2000);
    expect(stopped).toMatchObject({
      reason: "time",
      message: "the time 23:30:00 left the 06:00–23:00 window",
    });
    await haltedForGood(sys);
  });

  it("follows the configured WINDOW_TO", async () => {
    sys = await startRequirementSystem({
      scene: reqScene("room-12x12"),
      clockStart: "10:00",
      windowTo: "10:01",
    });
    await sys.ready();
    await cleaning(sys);
    const stopped = await sys.untilPhase(["stopped", "done"], 120_000);
    expect(stopped).toMatchObject({
      reason: "time",
      message: "the time 10:01:00 left the 06:00–10:01 window",
    });
    await haltedForGood(sys);
  });

  it("stops when the clock goes silent for SENSOR_TIMEOUT_MS", async () => {
    sys = await startRequirementSystem({ scene: reqScene("room-12x12"), roles: WITHOUT_DEVICES });
    const devices = await fakeDevices(sys);
    await sys.ready();
    await cleaning(sys);
    await sys.t.runFor(3000);
    devices.stopClock();
    const stopped = await sys.untilPhase("stopped", 10_000);
    expect(stopped.reason).toBe("sensor-timeout");
    expect(stopped.message).toMatch(/^no reading from the clock for 5\.\d s$/);
    await haltedForGood(sys);
  });
});

import { describe, expect, it } from "vitest";
import {
  expectHaltedForGood,
  fakeDevices,
  reqScene,
  startCleaning,
  systemPerTest,
  WITHOUT_DEVICES,
} from "./support.js";

/**
 * R-TimeKo: stop when the clock leaves the time window while cleaning (the window's end is excluded:
 * 06:00–23:00 ends at 23:00:00), and when the clock goes silent. The robot halts (sim ground truth), the
 * lamp goes off, no map is saved. room-12x12 takes well over a minute of sim time to clean.
 */
describe("R-TimeKo", () => {
  const boot = systemPerTest();

  it("stops at 23:00:00, the end of the default window", async () => {
    const sys = await boot({ scene: reqScene("room-12x12"), clockStart: "22:59" });
    await sys.ready();
    await startCleaning(sys);
    const stopped = await sys.untilPhase(["stopped", "done"], 120_000);
    expect(stopped).toMatchObject({
      reason: "time",
      message: "the time 23:00:00 left the 06:00–23:00 window",
    });
    expect(Math.round(sys.t.clock.now() / 1000)).toBe(60);
    await expectHaltedForGood(sys);
  });

  it("stops when an admin sets the clock outside the window mid-run", async () => {
    const sys = await boot({ scene: reqScene("room-12x12") });
    await sys.ready();
    await startCleaning(sys);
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
    await expectHaltedForGood(sys);
  });

  it("follows the configured WINDOW_TO", async () => {
    const sys = await boot({
      scene: reqScene("room-12x12"),
      clockStart: "10:00",
      windowTo: "10:01",
    });
    await sys.ready();
    await startCleaning(sys);
    const stopped = await sys.untilPhase(["stopped", "done"], 120_000);
    expect(stopped).toMatchObject({
      reason: "time",
      message: "the time 10:01:00 left the 06:00–10:01 window",
    });
    await expectHaltedForGood(sys);
  });

  it("stops when the clock goes silent for SENSOR_TIMEOUT_MS", async () => {
    const sys = await boot({ scene: reqScene("room-12x12"), roles: WITHOUT_DEVICES });
    const devices = await fakeDevices(sys);
    await sys.ready();
    await startCleaning(sys);
    await sys.t.runFor(3000);
    devices.stopClock();
    const stopped = await sys.untilPhase("stopped", 10_000);
    expect(stopped.reason).toBe("sensor-timeout");
    expect(stopped.message).toMatch(/^no reading from the clock for 5\.\d s$/);
    await expectHaltedForGood(sys);
  });
});

import { describe, expect, it } from "vitest";
import { fakeDevices, systemPerTest, WITHOUT_DEVICES, type RequirementSystem } from "./support.js";

/**
 * R-TimeOk: start only if the clock is inside the time window (WINDOW_FROM–WINDOW_TO, 06:00–23:00 by
 * default; from included, to excluded; a window with from > to wraps midnight). The clock is the devices
 * role's virtual one (CLOCK_START, running on virtual time), or one the test plays.
 */
describe("R-TimeOk", () => {
  const boot = systemPerTest();

  const refused = async (s: RequirementSystem, reason: RegExp) => {
    const start = await s.command("start");
    expect(start.status).toBe(409);
    expect(start.body.reason).toMatch(reason);
    await s.t.runFor(2000);
    expect(s.rec.moves).toEqual([]);
    expect(s.world().pose()).toMatchObject({ col: 0, row: 0 });
    expect(s.now()?.phase).toBe("idle");
  };

  it("refuses a START before the window opens, then cleans the room to done once it is open", async () => {
    const sys = await boot({ clockStart: "05:59" });
    await sys.ready();
    expect(sys.now()?.conditions).toMatchObject({ timeOk: false, window: { from: "06:00", to: "23:00" } });
    await refused(sys, /^the time 05:59:0\d is outside the 06:00–23:00 window$/);
    await sys.t.runUntil(() => sys?.now()?.conditions.clock === "06:00:00", { what: "06:00:00" });
    expect(sys.now()?.conditions.timeOk).toBe(true);
    const end = await sys.runToEnd();
    expect(end.phase, end.message ?? "").toBe("done");
    expect(sys.truth().cleaned).toBe(16);
  });

  it("follows the configured window, also across midnight", async () => {
    {
      // refused first, in a system of its own
      const sys = await boot({ clockStart: "10:00", windowFrom: "22:00", windowTo: "06:00" });
      await sys.ready();
      await refused(sys, /^the time 10:00:0\d is outside the 22:00–06:00 window$/);
      await sys.stop();
    }

    const sys = await boot({ clockStart: "23:30", windowFrom: "22:00", windowTo: "06:00" });
    await sys.ready();
    expect((await sys.command("start")).status).toBe(202);
    await sys.untilPhase("cleaning");
    await sys.t.runFor(2000);
    expect(sys.rec.driving.length).toBeGreaterThan(0);
  });

  it("refuses a START when no clock has been heard", async () => {
    const sys = await boot({ roles: WITHOUT_DEVICES });
    await fakeDevices(sys, { clock: null });
    await sys.ready({ sensors: false });
    await sys.t.runUntil(() => sys?.now()?.conditions.temperature === 21.5);
    expect(sys.now()?.conditions.clock).toBeNull();
    await refused(sys, /^no reading from the clock yet$/);
  });

  it("refuses a START when the clock has gone silent (a stale reading)", async () => {
    const sys = await boot({ roles: WITHOUT_DEVICES, sensorTimeoutMs: 5000 });
    const devices = await fakeDevices(sys, { clock: "10:00:00" });
    await sys.ready();
    devices.stopClock();
    await sys.t.runFor(6000);
    await refused(sys, /^no reading from the clock for [67]\.\d s$/);
  });
});

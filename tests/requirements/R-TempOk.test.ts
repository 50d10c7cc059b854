import { describe, expect, it } from "vitest";
import { fakeDevices, systemPerTest, WITHOUT_DEVICES, type RequirementSystem } from "./support.js";

/**
 * R-TempOk: start only if the temperature is not above the threshold (MAX_TEMPERATURE, 25 °C by default).
 * The thermometer is the devices role's virtual one (TEMPERATURE, or set by an admin through
 * PUT /api/devices/thermometer), or one the test plays; a START without a fresh reading is refused too.
 */
describe("R-TempOk", () => {
  const boot = systemPerTest();

  const refused = async (s: RequirementSystem, reason: string | RegExp) => {
    const start = await s.command("start");
    expect(start.status).toBe(409);
    expect(start.body.accepted).toBe(false);
    if (typeof reason === "string") expect(start.body.reason).toBe(reason);
    else expect(start.body.reason).toMatch(reason);
    await s.t.runFor(3000);
    expect(s.rec.moves).toEqual([]);
    expect(s.world().isMoving()).toBe(false);
    expect(s.world().pose()).toMatchObject({ col: 0, row: 0 });
    expect(s.now()?.phase).toBe("idle");
  };

  it("refuses a START when it is too hot, then cleans the room to done once it is not", async () => {
    const sys = await boot({ temperature: 27 });
    await sys.ready();
    expect(sys.now()?.conditions).toMatchObject({
      temperature: 27,
      temperatureOk: false,
      maxTemperature: 25,
    });
    await refused(sys, "temperature 27.0 °C is above the 25.0 °C limit");
    const set = await sys.t.api.json("PUT", "/api/devices/thermometer", { value: 24 });
    expect(set).toEqual({ status: 200, body: { value: 24 } });
    await sys.t.settle();
    expect(sys.now()?.conditions).toMatchObject({ temperature: 24, temperatureOk: true });
    const end = await sys.runToEnd();
    expect(end.phase, end.message ?? "").toBe("done");
    expect(sys.truth().cleaned).toBe(16);
  });

  it("starts at exactly the threshold (not above it)", async () => {
    const sys = await boot({ temperature: 25 });
    await sys.ready();
    expect((await sys.command("start")).status).toBe(202);
    await sys.untilPhase("cleaning");
    await sys.t.runFor(2000);
    expect(sys.rec.driving.length).toBeGreaterThan(0);
  });

  it("judges by the configured MAX_TEMPERATURE", async () => {
    const sys = await boot({ temperature: 21.5, maxTemperature: 20 });
    await sys.ready();
    await refused(sys, "temperature 21.5 °C is above the 20.0 °C limit");
  });

  it("refuses a START when no thermometer has been heard", async () => {
    const sys = await boot({ roles: WITHOUT_DEVICES });
    await sys.ready({ sensors: false });
    expect(sys.now()?.conditions.temperature).toBeNull();
    // no devices at all: the refusal names every reason that holds, the clock's too (issue 11)
    await refused(sys, "no reading from the thermometer yet; no reading from the clock yet");
  });

  it("refuses a START when the thermometer has gone silent (a stale reading)", async () => {
    const sys = await boot({ roles: WITHOUT_DEVICES, sensorTimeoutMs: 5000 });
    const devices = await fakeDevices(sys, { temperature: 20 });
    await sys.ready();
    devices.stopThermometer();
    await sys.t.runFor(6000);
    await refused(sys, /^no reading from the thermometer for [67]\.\d s$/);
  });
});

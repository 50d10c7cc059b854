import { describe, expect, it } from "vitest";
import {
  expectHaltedForGood,
  fakeDevices,
  publicScene,
  startCleaning,
  systemPerTest,
  WITHOUT_DEVICES,
} from "./support.js";

/**
 * R-TempKo: stop when the temperature rises above the threshold while cleaning, and when the thermometer
 * goes silent (a temperature nobody knows is not "not above"). The robot halts (sim ground truth), the lamp
 * goes off, no map is saved.
 */
describe("R-TempKo", () => {
  const boot = systemPerTest();

  it("stops when an admin's thermometer reading goes above the limit mid-run", async () => {
    const sys = await boot({ scene: publicScene("empty-8x8") });
    await sys.ready();
    await startCleaning(sys);
    await sys.t.runFor(4000);
    expect(await sys.t.api.json("PUT", "/api/devices/thermometer", { value: 27 })).toEqual({
      status: 200,
      body: { value: 27 },
    });
    const stopped = await sys.untilPhase("stopped", 2000);
    expect(stopped).toMatchObject({
      reason: "temperature",
      message: "temperature 27.0 °C rose above the 25.0 °C limit",
    });
    await expectHaltedForGood(sys);
  });

  it("stops when a rising temperature crosses the limit (THERMOMETER=ramp)", async () => {
    // 24.5 °C rising 1 °C a minute: above 25.0 °C after 30 s, ten seconds before the room would be clean
    const sys = await boot({
      scene: publicScene("empty-8x8"),
      thermometer: "ramp",
      temperature: 24.5,
      thermometerRamp: 1,
    });
    await sys.ready();
    await startCleaning(sys);
    const stopped = await sys.untilPhase(["stopped", "done"], 60_000);
    expect(stopped.reason).toBe("temperature");
    expect(stopped.message).toMatch(/^temperature 25\.\d °C rose above the 25\.0 °C limit$/);
    expect(sys.t.clock.now()).toBeGreaterThanOrEqual(30_000);
    await expectHaltedForGood(sys);
  });

  it("stops when the thermometer goes silent for SENSOR_TIMEOUT_MS", async () => {
    const sys = await boot({
      scene: publicScene("empty-8x8"),
      roles: WITHOUT_DEVICES,
      sensorTimeoutMs: 5000,
    });
    const devices = await fakeDevices(sys);
    await sys.ready();
    await startCleaning(sys);
    await sys.t.runFor(3000);
    devices.stopThermometer();
    const silentAt = sys.t.clock.now();
    const stopped = await sys.untilPhase("stopped", 10_000);
    expect(stopped.reason).toBe("sensor-timeout");
    expect(stopped.message).toMatch(/^no reading from the thermometer for 5\.\d s$/);
    expect(sys.t.clock.now() - silentAt).toBeLessThan(6500);
    await expectHaltedForGood(sys);
  });
});

import { existsSync } from "node:fs";
import path from "node:path";
import { afterEach, describe, expect, it } from "vitest";
import {
  fakeDevices,
  publicScene,
  startRequirementSystem,
  WITHOUT_DEVICES,
  type RequirementSystem,
} from "./support.js";

/**
 * R-TempKo: stop when the temperature rises above the threshold while cleaning, and when the thermometer
 * goes silent (a temperature nobody knows is not "not above"). The robot halts (sim ground truth), the lamp
 * goes off, no map is saved.
 */
describe("R-TempKo", () => {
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

  it("stops when an admin's thermometer reading goes above the limit mid-run", async () => {
    sys = await startRequirementSystem({ scene: publicScene("empty-8x8") });
    await sys.ready();
    await cleaning(sys);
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
    await haltedForGood(sys);
  });

  it("stops when a rising temperature crosses the limit (THERMOMETER=ramp)", async () => {
    // 24.5 °C rising 1 °C a minute: above 25.0 °C after 30 s, ten seconds before the room would be clean
    sys = await startRequirementSystem({
      scene: publicScene("empty-8x8"),
      thermometer: "ramp",
      temperature: 24.5,
      thermometerRamp: 1,
    });
    await sys.ready();
    await cleaning(sys);
    const stopped = await sys.untilPhase(["stopped", "done"], 60_000);
    expect(stopped.reason).toBe("temperature");
    expect(stopped.message).toMatch(/^temperature 25\.\d °C rose above the 25\.0 °C limit$/);
    expect(sys.t.clock.now()).toBeGreaterThanOrEqual(30_000);
    await haltedForGood(sys);
  });

  it("stops when the thermometer goes silent for SENSOR_TIMEOUT_MS", async () => {
    sys = await startRequirementSystem({
      scene: publicScene("empty-8x8"),
      roles: WITHOUT_DEVICES,
      sensorTimeoutMs: 5000,
    });
    const devices = await fakeDevices(sys);
    await sys.ready();
    await cleaning(sys);
    await sys.t.runFor(3000);
    devices.stopThermometer();
    const silentAt = sys.t.clock.now();
    const stopped = await sys.untilPhase("stopped", 10_000);
    expect(stopped.reason).toBe("sensor-timeout");
    expect(stopped.message).toMatch(/^no reading from the thermometer for 5\.\d s$/);
    expect(sys.t.clock.now() - silentAt).toBeLessThan(6500);
    await haltedForGood(sys);
  });
});

import { afterEach, describe, expect, it } from "vitest";
import { DevicesComponent } from "../../../server/composition/DevicesComponent.js";
import { startTestSystem, type TestSystem } from "../../helpers/testSystem.js";
import { cleaningWithTheLampOn, FaultRecorder } from "./faultSupport.js";

const SENSOR_TIMEOUT_MS = 5000;

/**
 * Issue 7, fault "sensor silence → sensor-timeout stop", with the product's own devices role (not a fake):
 * the test stops one sensor of the system's devices component mid-run, the way an unplugged thermometer
 * (or a crashed clock service) goes silent. The
 * R-TempKo/R-TimeKo tests cover the same rule with test-made sensors.
 */
describe("fault: a sensor goes silent mid-run", () => {
  let t: TestSystem | undefined;
  afterEach(async () => {
    await t?.stop();
    t = undefined;
  });

  it.each([
    ["thermometer", /^no reading from the thermometer for 5\.\d s$/],
    ["clock", /^no reading from the clock for 5\.\d s$/],
  ] as const)(
    "the %s stops publishing: the run stops with sensor-timeout, robot halted, lamp off",
    async (sensor, message) => {
      t = await startTestSystem({ sensorTimeoutMs: SENSOR_TIMEOUT_MS, blinkMs: 2000 }, { simTickMs: 250 });
      const sys = t;
      const rec = await FaultRecorder.on(await sys.system.connectBus("recorder"));
      await cleaningWithTheLampOn(sys, rec);
      await sys.runFor(3000);
      expect(rec.state?.phase).toBe("cleaning");

      const devices = sys.system.components.get("devices", DevicesComponent);
      const component = devices?.parts.find((c) => c.name === sensor);
      if (!component) throw new Error(`the devices role has no ${sensor}`);
      await component.stop();
      const silentAt = sys.clock.now();
      const movesBefore = rec.moves.length;
      await sys.runUntil(() => rec.state?.phase === "stopped", {
        maxSimMs: SENSOR_TIMEOUT_MS + 2000,
        what: "the stop",
      });
      const stopped = rec.state;
      expect(stopped?.reason).toBe("sensor-timeout");
      expect(stopped?.message).toMatch(message);
      // its last reading came at most a period (1 s) before the silence; the cleaner's timer is due the very
      // ms that reading turns stale (session/nextDeadline.ts), so the stop is never later than the timeout
      const late = (stopped?.endedAt ?? 0) - silentAt;
      expect(late).toBeGreaterThan(SENSOR_TIMEOUT_MS - 1000);
      expect(late).toBeLessThanOrEqual(SENSOR_TIMEOUT_MS);

      // halted: the stop's last word to the robot is `h`, and the robot stays put from then on
      expect(rec.moves.slice(movesBefore).at(-1)?.move).toBe("h");
      await sys.runFor(1000);
      const world = sys.system.sim?.world;
      const pose = world?.pose();
      const moves = rec.moves.length;
      const lampOns = rec.lampCtrl.filter((c) => c.payload === "on").length;
      await sys.runFor(6000);
      expect(world?.pose()).toEqual(pose);
      expect(rec.moves.length).toBe(moves);
      // the lamp went off and stays off: the blinker stopped, the Hue adapter switched the bridge's light off
      expect(rec.lampCtrl.at(-1)?.payload).toBe("off");
      expect(rec.lampCtrl.filter((c) => c.payload === "on").length).toBe(lampOns);
      expect(rec.bridgeLightOn).toBe(false);
      expect(rec.state?.lamp).toBe("off");
    },
  );
});

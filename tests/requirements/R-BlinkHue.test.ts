import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { startTestSystem, TEST_PASSWORD, type TestSystem } from "../helpers/testSystem.js";

const USER = "r-blinkhue-whitelisted-user";

interface HueLight {
  name: string;
  state: { on: boolean; bri: number; reachable: boolean };
}

/**
 * R-BlinkHue: blink the Hue lamp while cleaning (virtual robot); lamp off when not cleaning. The whole system
 * on a virtual clock, its embedded mock Hue bridge on a random port; the lamp is read at the bridge itself,
 * over HTTP, as any Hue client would see it (GET /api/{user}/lights/{id}).
 */
describe("R-BlinkHue", () => {
  let t: TestSystem;
  let lightUrl: string;

  const lamp = async (): Promise<HueLight> => {
    const res = await fetch(lightUrl);
    expect(res.status).toBe(200);
    return (await res.json()) as HueLight;
  };

  beforeAll(async () => {
    t = await startTestSystem({ hueUsername: USER, blinkMs: 500 });
    const port = t.system.ports.hueMock;
    if (!port) throw new Error("the system runs no mock Hue bridge");
    lightUrl = `http://127.0.0.1:${port}/api/${USER}/lights/1`;
    expect((await t.api.login("admin", TEST_PASSWORD)).status).toBe(200);
    await t.runUntil(
      async () => (await t.state()).robotConnected && (await t.state()).conditions.sonar1 !== null,
      {
        what: "the robot at the start point",
      },
    );
  });
  afterAll(async () => {
    await t?.stop();
  });

  it("is off before START", async () => {
    await t.runFor(2000);
    expect((await lamp()).state.on).toBe(false);
  });

  it("alternates on and off every BLINK_MS at the bridge while cleaning", async () => {
    const start = await t.api.json<{ accepted: boolean }>("POST", "/api/robots/ddr/start");
    expect(start).toEqual({ status: 202, body: { accepted: true } });
    await t.runUntil(async () => (await t.state()).phase === "cleaning", { what: "phase cleaning" });
    await t.runUntil(async () => (await lamp()).state.on, { what: "the lamp on", maxSimMs: 1000 });
    expect((await lamp()).state).toMatchObject({ on: true, bri: 254, reachable: true });
    const seen: boolean[] = [];
    for (let i = 0; i < 8; i++) {
      await t.runFor(500);
      seen.push((await lamp()).state.on);
    }
    expect(seen).toEqual([false, true, false, true, false, true, false, true]);
    expect((await t.state()).phase).toBe("cleaning");
  });

  it("is off after STOP, and stays off", async () => {
    const stop = await t.api.json<{ accepted: boolean }>("POST", "/api/robots/ddr/stop");
    expect(stop.status).toBe(202);
    await t.runUntil(async () => (await t.state()).phase === "stopped", { what: "phase stopped" });
    // At most one Hue command per 100 ms: the off may wait for the last blink's slot.
    await t.runUntil(async () => !(await lamp()).state.on, { what: "the lamp off", maxSimMs: 100 });
    for (let i = 0; i < 4; i++) {
      await t.runFor(500);
      expect((await lamp()).state.on).toBe(false);
    }
  });
});

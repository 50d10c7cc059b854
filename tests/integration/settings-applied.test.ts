import { afterAll, beforeAll, describe, expect, it } from "vitest";
import type { RuntimeSettings } from "../../shared/settings.js";
import { startTestSystem, TEST_PASSWORD, type TestSystem } from "../helpers/testSystem.js";

/** An admin's PUT /api/settings reaches the cleaner: the next START is judged on the new limits. */
describe("runtime settings", () => {
  let t: TestSystem;
  beforeAll(async () => {
    t = await startTestSystem();
    expect((await t.api.login("admin", TEST_PASSWORD)).status).toBe(200);
    await t.runUntil(() => t.latest().conditions.sonar1 !== null, { what: "sonar1" });
  });
  afterAll(async () => {
    await t?.stop();
  });

  it("applies a lower temperature limit and a new window to the next START", async () => {
    const current = (await t.api.json<RuntimeSettings>("GET", "/api/settings")).body;
    const put = await t.api.json("PUT", "/api/settings", {
      ...current,
      maxTemperature: 20,
      window: { from: "08:00", to: "12:00" },
    });
    expect(put.status).toBe(200);
    await t.runUntil(() => t.latest().conditions.maxTemperature === 20, {
      what: "the new limit in the state",
    });
    expect(t.latest().conditions.window).toEqual({ from: "08:00", to: "12:00" });
    const refused = await t.api.json<{ accepted: boolean; reason: string }>("POST", "/api/robots/ddr/start");
    expect(refused.status).toBe(409);
    expect(refused.body.reason).toMatch(/21\.5 °C is above the 20\.0 °C limit/);

    await t.api.json("PUT", "/api/settings", { ...current, maxTemperature: 25 });
    await t.runUntil(() => t.latest().conditions.maxTemperature === 25, { what: "the limit back at 25" });
    const accepted = await t.api.json<{ accepted: boolean }>("POST", "/api/robots/ddr/start");
    expect(accepted).toEqual({ status: 202, body: { accepted: true } });
  });

  it("keeps a change made during a run for the next run", async () => {
    const current = (await t.api.json<RuntimeSettings>("GET", "/api/settings")).body;
    await t.runUntil(() => t.latest().phase === "cleaning", { what: "cleaning" });
    await t.api.json("PUT", "/api/settings", { ...current, maxTemperature: 21 });
    await t.runFor(3000);
    expect(t.latest().phase).toBe("cleaning"); // 21.5 °C would stop it if applied mid-run
    expect(t.latest().conditions.maxTemperature).toBe(25);
    expect((await t.api.json("POST", "/api/robots/ddr/stop")).status).toBe(202);
    await t.runUntil(() => t.latest().conditions.maxTemperature === 21, { what: "the change after the run" });
    expect(t.latest().phase).toBe("stopped");
  });
});

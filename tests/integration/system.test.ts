import { existsSync } from "node:fs";
import path from "node:path";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import type { RobotState } from "../../shared/state.js";
import { ApiClient } from "../helpers/ApiClient.js";
import { startTestSystem, TEST_PASSWORD, type TestSystem } from "../helpers/testSystem.js";

/**
 * The whole system in one process on random ports: real broker, real TCP sim, real HTTP, virtual clock.
 * Log in over HTTP, START, see cleaning, STOP, see stopped/user.
 */
describe("the whole system, in-process", () => {
  let t: TestSystem;

  beforeAll(async () => {
    t = await startTestSystem();
  });
  afterAll(async () => {
    await t?.stop();
  });

  it("answers health without a login, and 401 on every other route", async () => {
    const anon = new ApiClient(t.system.url);
    const health = await anon.json<{ ok: boolean }>("GET", "/api/health");
    expect(health).toMatchObject({ status: 200, body: { ok: true } });
    for (const [method, route] of [
      ["GET", "/api/robots"],
      ["GET", "/api/robots/ddr"],
      ["GET", "/api/session"],
      ["POST", "/api/robots/ddr/start"],
      ["POST", "/api/robots/ddr/stop"],
      ["PUT", "/api/devices/thermometer"],
    ] as const) {
      const res = await anon.request(method, route, method === "GET" ? undefined : {});
      expect(res.status, `${method} ${route}`).toBe(401);
    }
  });

  it("refuses a wrong password and accepts the right one", async () => {
    const wrong = await new ApiClient(t.system.url).login("admin", "not-the-password");
    expect(wrong.status).toBe(401);
    const res = await t.api.login("admin", TEST_PASSWORD);
    expect(res.status).toBe(200);
    const body = (await res.json()) as { user: { name: string }; csrfToken: string };
    expect(body.user.name).toBe("admin");
    expect(body.csrfToken.length).toBeGreaterThan(20);
    expect(t.api.cookie("ddr.sid")).toBeDefined();
    const session = await t.api.json<{ user: { name: string } }>("GET", "/api/session");
    expect(session.body.user.name).toBe("admin");
  });

  it("starts idle at the start point, seen by sonar1", async () => {
    await t.runUntil(() => t.latest().conditions.sonar1 !== null, { what: "a sonar1 reading" });
    const state = await t.state();
    expect(state.phase).toBe("idle");
    expect(state.pose).toEqual({ col: 0, row: 0, facing: "s" });
    expect(state.conditions.sonar1).toBeLessThanOrEqual(1);
    expect(state.map).toHaveLength(8);
  });

  it("refuses START without the CSRF token", async () => {
    const res = await t.api.request("POST", "/api/robots/ddr/start", undefined, { "x-csrf-token": "forged" });
    expect(res.status).toBe(403);
    expect((await t.state()).phase).toBe("idle");
  });

  it("refuses START when it is too hot, with a sentence, and changes nothing", async () => {
    expect((await t.api.json("PUT", "/api/devices/thermometer", { value: 27 })).status).toBe(200);
    const start = await t.api.json<{ accepted: boolean; reason: string }>("POST", "/api/robots/ddr/start");
    expect(start.status).toBe(409);
    expect(start.body.accepted).toBe(false);
    expect(start.body.reason).toMatch(/27\.0 °C.*25\.0 °C/);
    expect((await t.state()).phase).toBe("idle");
    expect((await t.api.json("PUT", "/api/devices/thermometer", { value: 21.5 })).status).toBe(200);
  });

  it("validates device bodies with a 400 naming the field", async () => {
    const bad = await t.api.json<{ error: string }>("PUT", "/api/devices/thermometer", { value: "hot" });
    expect(bad.status).toBe(400);
    expect(bad.body.error).toMatch(/^value: /);
    const badClock = await t.api.json<{ error: string }>("PUT", "/api/devices/clock", { time: "25:00" });
    expect(badClock.status).toBe(400);
    expect(badClock.body.error).toMatch(/^time: /);
  });

  it("STARTs, cleans (the simulated robot moves), and STOPs with reason user", async () => {
    const start = await t.api.json<{ accepted: boolean }>("POST", "/api/robots/ddr/start");
    expect(start).toEqual({ status: 202, body: { accepted: true } });
    await t.runUntil(() => t.latest().phase === "cleaning", { what: "phase cleaning" });
    const sim = t.system.sim;
    if (!sim) throw new Error("no sim in this system");
    await t.runUntil(() => t.latest().moves >= 6, { what: "six moves" });
    const moved = sim.world.visitedGrid().join("").split("1").length - 1;
    expect(moved).toBeGreaterThan(1); // ground truth: the robot's centre entered more than its start tile
    const state: RobotState = await t.state();
    expect(state.lamp).not.toBe("unknown");
    expect(state.map.join("")).toMatch(/1/);

    const stop = await t.api.json<{ accepted: boolean }>("POST", "/api/robots/ddr/stop");
    expect(stop.status).toBe(202);
    await t.runUntil(() => t.latest().phase === "stopped", { what: "phase stopped" });
    const stopped = await t.state();
    expect(stopped.reason).toBe("user");
    await t.runFor(2000);
    expect(sim.world.isMoving()).toBe(false);
    const pose = sim.world.pose();
    await t.runFor(2000);
    expect(sim.world.pose()).toEqual(pose);
    expect(existsSync(path.join(t.mapsDir, "empty-8x8.json"))).toBe(false); // a stopped run saves no map
  });
});

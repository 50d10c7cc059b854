import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { MockHueBridge } from "../../../server/devices/hue-mock/MockHueBridge.js";
import { VirtualClock } from "../../../shared/clock.js";
import { silentLogger } from "../../../shared/logger.js";
import type { HueLampStatus } from "../../../shared/messages.js";
import { topics } from "../../../shared/topics.js";
import { startTestSystem, TEST_PASSWORD, type TestSystem } from "../../helpers/testSystem.js";

const USER = "paired-user-of-a-real-bridge";

/**
 * The lamp never blocks or stops cleaning: the whole system against a Hue bridge of its own (HUE_BRIDGE_URL),
 * which goes away in the middle of a run and comes back.
 */
describe("a Hue bridge that goes away while cleaning", () => {
  let t: TestSystem;
  let bridge: MockHueBridge;
  const statuses: HueLampStatus[] = [];
  const log: string[] = [];
  const puts = () => bridge.requests.filter((q) => q.method === "PUT").length;
  const lampOn = () => bridge.model.lights.get("1")?.state.on ?? false;

  beforeAll(async () => {
    bridge = new MockHueBridge({
      host: "127.0.0.1",
      port: 0,
      clock: new VirtualClock(0),
      logger: silentLogger,
      whitelist: [USER],
    });
    await bridge.start();
    t = await startTestSystem({ hueBridgeUrl: bridge.url, hueUsername: USER });
    const watcher = await t.system.connectBus("lamp-watcher");
    await watcher.subscribe(topics.hueLampStatus(), (s) => statuses.push(s));
    await watcher.subscribe(topics.log("ddr"), (e) => log.push(e.message));
    expect((await t.api.login("admin", TEST_PASSWORD)).status).toBe(200);
  });
  afterAll(async () => {
    await t?.stop();
    await bridge?.stop();
  });

  it("runs no embedded mock when HUE_BRIDGE_URL is set, and drives that bridge", async () => {
    expect(t.system.ports.hueMock).toBeNull();
    await t.runUntil(async () => (await t.state()).robotConnected, { what: "the robot" });
    expect(await t.api.json("POST", "/api/robots/ddr/start")).toEqual({
      status: 202,
      body: { accepted: true },
    });
    await t.runUntil(async () => (await t.state()).phase === "cleaning", { what: "phase cleaning" });
    await t.runFor(2000);
    expect(puts()).toBeGreaterThanOrEqual(4);
    expect(statuses.at(-1)).toMatchObject({ reachable: true, error: null });
  });

  it("goes on cleaning while the bridge is down, reporting the lamp unreachable", async () => {
    await bridge.stop();
    const before = await t.state();
    await t.runFor(8000);
    const during = await t.state();
    expect(during.phase).toBe("cleaning");
    expect(during.moves).toBeGreaterThan(before.moves + 5);
    expect(statuses.at(-1)).toMatchObject({ reachable: false });
    expect(statuses.at(-1)?.error).toMatch(/cannot reach the bridge/);
    // …and the robot's state and event log say so, for the console.
    expect(during.lampStatus).toMatchObject({ reachable: false });
    expect(log.filter((l) => /Hue lamp is unreachable.*cleaning goes on/.test(l))).toHaveLength(1);
  });

  it("blinks the lamp again once the bridge is back, and turns it off at STOP", async () => {
    const putsBefore = puts();
    await bridge.start();
    await t.runFor(7000);
    expect((await t.state()).phase).toBe("cleaning");
    expect(puts()).toBeGreaterThan(putsBefore + 4);
    expect(statuses.at(-1)).toMatchObject({ reachable: true, error: null });
    expect((await t.state()).lampStatus).toEqual({ reachable: true, error: null });
    expect(log.at(-1)).toBe("the Hue lamp is reachable again");
    const seen = new Set<boolean>();
    for (let i = 0; i < 4; i++) {
      await t.runFor(500);
      seen.add(lampOn());
    }
    expect(seen).toEqual(new Set([true, false]));
    expect((await t.api.json("POST", "/api/robots/ddr/stop")).status).toBe(202);
    await t.runUntil(async () => (await t.state()).phase === "stopped", { what: "phase stopped" });
    await t.runFor(200);
    expect(lampOn()).toBe(false);
  });
});

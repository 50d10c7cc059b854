import { afterEach, describe, expect, it } from "vitest";
import { CleanerComponent } from "../../server/composition/CleanerComponent.js";
import { startTestSystem, TEST_PASSWORD, type TestSystem } from "../helpers/testSystem.js";

/**
 * The cleaner holds a timer only while its session needs one (a sensor deadline, a move timeout, a wait),
 * exactly one, due at the deadline: proven on the VirtualClock's own count of pending timers, by taking the
 * cleaner out of the running system and seeing how many timers go with it.
 */
describe("the cleaner's timer", () => {
  let t: TestSystem | undefined;
  afterEach(async () => {
    await t?.stop();
    t = undefined;
  });

  const cleanerOf = (sys: TestSystem) => {
    const cleaner = sys.system.components.get("cleaner-ddr", CleanerComponent)?.cleaner;
    if (!cleaner) throw new Error("no cleaner-ddr running");
    return cleaner;
  };

  it("idle: none (taking the cleaner away leaves the clock's timers as they were)", async () => {
    t = await startTestSystem({}, { simTickMs: 250 });
    await t.runUntil(() => t?.latest().conditions.sonar1 !== null, { what: "the robot seen at its start" });
    await t.runFor(3000); // sensors come in: an idle cleaner asks for nothing
    expect(cleanerOf(t).timerAt).toBeNull();
    const pending = t.clock.pending();
    await t.system.components.remove("cleaner-ddr");
    expect(t.clock.pending()).toBe(pending);
  });

  it("cleaning: exactly one, due at its next deadline; none again once stopped", async () => {
    t = await startTestSystem({ sensorTimeoutMs: 5000 }, { simTickMs: 250 });
    const sys = t;
    expect((await sys.api.login("admin", TEST_PASSWORD)).status).toBe(200);
    await sys.runUntil(() => sys.latest().conditions.sonar1 !== null, {
      what: "the robot seen at its start",
    });
    expect((await sys.api.json("POST", "/api/robots/ddr/start")).status).toBe(202);
    await sys.runUntil(() => sys.latest().moves >= 3, { what: "three moves" });
    const cleaner = cleanerOf(sys);
    const at = cleaner.timerAt;
    // the next deadline is a sensor's (readings every second, 5 s to go stale) or the move's: within 5.5 s
    expect(at).not.toBeNull();
    expect(at).toBeGreaterThan(sys.clock.now());
    expect(at).toBeLessThanOrEqual(sys.clock.now() + 5500);

    expect((await sys.api.json("POST", "/api/robots/ddr/stop")).status).toBe(202);
    await sys.runUntil(() => sys.latest().phase === "stopped", { what: "stopped" });
    expect(cleaner.timerAt).toBeNull();
  });

  it("a waiting cleaner's one timer is the clock's: the cleaner away, one timer fewer", async () => {
    t = await startTestSystem({}, { simTickMs: 250 });
    const sys = t;
    expect((await sys.api.login("admin", TEST_PASSWORD)).status).toBe(200);
    await sys.runUntil(() => sys.latest().conditions.sonar1 !== null, {
      what: "the robot seen at its start",
    });
    expect((await sys.api.json("POST", "/api/robots/ddr/start")).status).toBe(202);
    await sys.runUntil(() => sys.latest().moves >= 2, { what: "two moves" });
    expect(cleanerOf(sys).timerAt).not.toBeNull();
    const pending = sys.clock.pending();
    await sys.system.components.remove("cleaner-ddr");
    expect(sys.clock.pending()).toBe(pending - 1);
  });
});

import { afterEach, describe, expect, it } from "vitest";
import type { HistoryReply } from "../../../shared/api.js";
import { startTestSystem, TEST_PASSWORD, type TestSystem } from "../../helpers/testSystem.js";

/**
 * The run history, recorded by the console from the state stream of real runs (REST → broker → cleaner →
 * adapter → sim, on the virtual clock), as GET /api/history serves it.
 */
describe("the run history", () => {
  let t: TestSystem | undefined;
  afterEach(async () => {
    await t?.stop();
    t = undefined;
  });

  const boot = async () => {
    // the lamp is not under test here: it blinks every 5 s, not 500 ms (R-BlinkHue tests that), which spares
    // the run hundreds of lamp messages and Hue requests
    const sys = await startTestSystem({ blinkMs: 5000 });
    t = sys;
    expect((await sys.api.login("admin", TEST_PASSWORD)).status).toBe(200);
    await sys.runUntil(() => sys.latest().conditions.sonar1 !== null, { what: "sonar1" });
    return sys;
  };

  it("records a run STOPped by a user: who, why, coverage, duration, moves, bumps", async () => {
    const sys = await boot();
    expect((await sys.api.json<HistoryReply>("GET", "/api/history")).body.runs).toEqual([]);
    expect((await sys.api.json("POST", "/api/robots/ddr/start")).status).toBe(202);
    await sys.runUntil(() => sys.latest().moves >= 8, { what: "eight moves" });
    const running = await sys.api.json<HistoryReply>("GET", "/api/history");
    expect(running.body.runs).toMatchObject([{ outcome: "running", user: "admin", endedAt: null }]);

    expect((await sys.api.json("POST", "/api/robots/ddr/stop")).status).toBe(202);
    await sys.runUntil(() => sys.latest().phase === "stopped", { what: "stopped" });
    const end = sys.latest();
    const { body } = await sys.api.json<HistoryReply>("GET", "/api/history");
    expect(body.runs).toHaveLength(1);
    const run = body.runs[0];
    expect(run).toMatchObject({
      robot: "ddr",
      room: "empty-8x8",
      user: "admin",
      outcome: "stopped",
      reason: "user",
      message: "stopped by admin",
      coverage: end.progress,
      moves: end.moves,
      bumps: end.bumps,
      durationMs: (end.endedAt ?? 0) - (end.startedAt ?? 0),
    });
    expect(run?.coverage).toBeGreaterThan(0);
    expect(run?.durationMs).toBeGreaterThan(0);
    expect(run?.endedAt).toBeGreaterThanOrEqual(run?.startedAt ?? Infinity);

    expect((await sys.api.json<HistoryReply>("GET", "/api/history?robot=other")).body.runs).toEqual([]);
  });

  it("records a complete run as done with full coverage", async () => {
    const sys = await boot();
    expect((await sys.api.json("POST", "/api/robots/ddr/start")).status).toBe(202);
    await sys.runUntil(() => ["done", "stopped"].includes(sys.latest().phase), {
      maxSimMs: 30 * 60_000,
      what: "the end of the run",
    });
    const { body } = await sys.api.json<HistoryReply>("GET", "/api/history?limit=5");
    expect(body.runs).toMatchObject([{ outcome: "done", reason: null, coverage: 1, user: "admin" }]);
    expect(body.runs[0]?.moves).toBeGreaterThan(60);
  });
});

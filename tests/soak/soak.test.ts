import { describe, expect, it } from "vitest";
import { runSoak } from "./soak.js";

/**
 * Issue 7's soak, short: 10 minutes of simulated time (the full hour is `npm run soak`) of the whole system
 * with a ball and a cat in the room and a START or a STOP every few seconds. After the warm-up and at the
 * end, in the same situation (robot stopped, nothing in flight): heap after GC within 10 %, and the same
 * sockets, servers, timers, MQTT connections and listeners.
 */
describe("soak", () => {
  it("runs 10 simulated minutes of START/STOP with moving obstacles and holds nothing more at the end", async () => {
    // every 6th run to the end, not 8th: with every 8th, two runs to the end needed 16 STARTs in the 10
    // minutes, and a cleaner that waits a little longer for the cat gets 15 (the first run with a moving
    // object met backing into it waiting for its recheck: 15 STARTs, 1 done)
    const report = await runSoak({ simMs: 10 * 60_000, warmupMs: 2 * 60_000, toEndEvery: 6 });
    expect(report.problems).toEqual([]);
    // it exercised the system: many runs, some to the end (map saved and loaded), bumps into both movers
    const { counts, warm } = report;
    expect(counts.refused).toBe(0);
    // (21 STOPs since the known-map tour sweeps the hallway's rows lengthwise: row 0, where a STOP may be
    // pressed, comes round less often than with lanes across it, which gave 28; 17 in the 10 minutes before
    // the cleaner waited for a moving object in its way instead of bumping it, 14 since)
    expect(counts.stops).toBeGreaterThanOrEqual(12);
    expect(counts.ended.done ?? 0).toBeGreaterThanOrEqual(2);
    expect(counts.collisions.cat ?? 0).toBeGreaterThan(0);
    expect(counts.collisions.ball ?? 0).toBeGreaterThan(0);
    // and the probe saw the system's parts, not an empty process
    expect(warm.buses).toBeGreaterThanOrEqual(7);
    expect(warm.listeners["bus handler"] ?? 0).toBeGreaterThan(10);
    expect(warm.listeners.Socket ?? 0).toBeGreaterThan(20);
    expect(warm.resources.TCPServerWrap ?? 0).toBeGreaterThanOrEqual(3);
    expect(warm.clockTimers).toBeGreaterThanOrEqual(3);
  });
});

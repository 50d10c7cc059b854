import { describe, expect, it } from "vitest";
import { SyncedRuns } from "../../../../client/src/views/replay/SyncedRuns.js";

describe("SyncedRuns", () => {
  it("shows both runs at the same time since their START until one is over, which then waits at its end", () => {
    const s = new SyncedRuns([60_000, 90_000]);
    expect(s.duration).toBe(90_000);
    expect(s.at(30_000)).toEqual([
      { t: 30_000, finished: false, finishedAt: 60_000 },
      { t: 30_000, finished: false, finishedAt: 90_000 },
    ]);
    expect(s.at(75_000)).toEqual([
      { t: 60_000, finished: true, finishedAt: 60_000 },
      { t: 75_000, finished: false, finishedAt: 90_000 },
    ]);
    expect(s.at(90_000).every((r) => r.finished)).toBe(true);
    expect(s.at(-1)[0]?.t).toBe(0);
  });

  it("names the run that finished first, none on a tie", () => {
    expect(new SyncedRuns([60_000, 90_000]).firstToFinish()).toBe(0);
    expect(new SyncedRuns([90_000, 60_000]).firstToFinish()).toBe(1);
    expect(new SyncedRuns([60_000, 60_000]).firstToFinish()).toBeNull();
    expect(new SyncedRuns([60_000]).firstToFinish()).toBeNull();
  });
});

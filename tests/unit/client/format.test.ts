import { describe, expect, it } from "vitest";
import {
  formatClockTime,
  formatDateTime,
  formatDuration,
  percent,
  elapsedMs,
} from "../../../client/src/format.js";

describe("the console's formatting", () => {
  it.each([
    [0, "0 s"],
    [4_200, "4 s"],
    [59_499, "59 s"],
    [59_500, "1 min 00 s"],
    [65_000, "1 min 05 s"],
    [3_599_000, "59 min 59 s"],
    [3_725_000, "1 h 02 min"],
    [-5_000, "0 s"],
  ])("formatDuration(%d) is %s", (ms, text) => {
    expect(formatDuration(ms)).toBe(text);
  });

  it("shows a virtual clock's ms since boot as +m:ss", () => {
    expect(formatClockTime(0)).toBe("+0:00");
    expect(formatClockTime(125_999)).toBe("+2:05");
  });

  it("shows wall-clock times as 24 h HH:MM:SS and dates as YYYY-MM-DD HH:MM, whatever the locale", () => {
    const afternoon = new Date(2026, 11, 17, 15, 4, 5).getTime();
    expect(formatClockTime(afternoon)).toBe("15:04:05");
    expect(formatClockTime(new Date(2026, 11, 17, 0, 0, 9).getTime())).toBe("00:00:09");
    expect(formatDateTime(afternoon)).toBe("2026-12-17 15:04");
  });

  it("rounds shares to whole percents", () => {
    expect(percent(0)).toBe("0 %");
    expect(percent(0.126)).toBe("13 %");
    expect(percent(1)).toBe("100 %");
  });

  it("elapsedMs: nothing before a run, to now while it runs, the run's own length after", () => {
    expect(elapsedMs("idle", null, null, 5_000)).toBeNull();
    expect(elapsedMs("cleaning", 10_000, null, 70_000)).toBe(60_000);
    expect(elapsedMs("returning", 10_000, null, 70_000)).toBe(60_000);
    expect(elapsedMs("stopped", 10_000, 40_000, 999_000)).toBe(30_000);
    expect(elapsedMs("done", 10_000, null, 25_000)).toBe(15_000);
  });
});

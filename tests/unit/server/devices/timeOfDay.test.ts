import { describe, expect, it } from "vitest";
import { formatTimeOfDay, parseTimeOfDay } from "../../../../server/devices/timeOfDay.js";

describe("time of day", () => {
  it.each([
    ["00:00", 0],
    ["10:05", 36_300_000],
    ["23:59:59", 86_399_000],
  ])("parses %s", (text, ms) => {
    expect(parseTimeOfDay(text)).toBe(ms);
  });

  it.each(["24:00", "9:00", "10:60", "10:00:60", "noon"])("refuses %s", (text) => {
    expect(() => parseTimeOfDay(text)).toThrow(/is not a time of day/);
  });

  it("formats and wraps around midnight", () => {
    expect(formatTimeOfDay(36_300_000)).toBe("10:05:00");
    expect(formatTimeOfDay(86_400_000 + 1000)).toBe("00:00:01");
    expect(formatTimeOfDay(-1000)).toBe("23:59:59");
  });
});

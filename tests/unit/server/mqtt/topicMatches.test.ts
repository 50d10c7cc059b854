import { describe, expect, it } from "vitest";
import { topicMatches } from "../../../../server/mqtt/topicMatches.js";

/** MQTT 3.1.1 §4.7 by the book, levels split: what topicMatches must agree with. */
function byLevels(filter: string, topic: string): boolean {
  const f = filter.split("/");
  const t = topic.split("/");
  for (let i = 0; i < f.length; i++) {
    if (f[i] === "#") return true;
    if (i >= t.length) return false;
    if (f[i] !== "+" && f[i] !== t[i]) return false;
  }
  return f.length === t.length;
}

describe("topicMatches", () => {
  it.each([
    ["ddr/+/state", "ddr/ddr/state", true],
    ["ddr/+/state", "ddr/ddr/state/x", false],
    ["ddr/+/state", "ddr/state", false],
    ["ddr/+/state", "ddr//state", true],
    ["ddr/#", "ddr", true],
    ["ddr/#", "ddr/a/b", true],
    ["ddr/#", "dd", false],
    ["#", "anything/at/all", true],
    ["+", "", true],
    ["+", "a/b", false],
    ["ddr/+", "ddr/", true],
    ["ddr/+/presence/+", "ddr/ddr/presence/cleaner", true],
    ["ddr/+/presence/+", "ddr/ddr/presence", false],
    ["ddr/sensors/sonar1", "ddr/sensors/sonar1", true],
    ["ddr/sensors/sonar1", "ddr/sensors/sonar10", false],
    ["ddr/+/move", "ddr/ddr/mov", false],
    ["ddr/+/move", "ddr/ddr/moves", false],
  ] as const)("%s on %s → %s", (filter, topic, expected) => {
    expect(topicMatches(filter, topic)).toBe(expected);
    expect(byLevels(filter, topic)).toBe(expected);
  });

  it("agrees with the split levels on every filter and topic of short levels", () => {
    // every topic of 0-3 levels of "", a, b, ab and every filter of 1-4 levels of those and + and #
    const words = ["", "a", "b", "ab"];
    const join = (levels: string[][], n: number): string[] =>
      n === 1
        ? levels.map((l) => l.join(""))
        : join(levels, n - 1).flatMap((s) => levels.map((l) => `${s}/${l.join("")}`));
    const topicLevels = words.map((w) => [w]);
    const filterLevels = [...topicLevels, ["+"], ["#"]];
    const topics = [1, 2, 3].flatMap((n) => join(topicLevels, n));
    const filters = [1, 2, 3, 4].flatMap((n) => join(filterLevels, n));
    let checked = 0;
    for (const filter of filters)
      for (const topic of topics) {
        expect(topicMatches(filter, topic), `${filter} on ${topic}`).toBe(byLevels(filter, topic));
        checked++;
      }
    expect(checked).toBe(filters.length * topics.length);
    expect(checked).toBeGreaterThan(100_000);
  });
});

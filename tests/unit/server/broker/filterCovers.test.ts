import { describe, expect, it } from "vitest";
import { filterCovers } from "../../../../server/broker/filterCovers.js";

describe("filterCovers", () => {
  it.each([
    ["ddr/+/state", "ddr/+/state", true],
    ["ddr/+/state", "ddr/ddr/state", true],
    ["ddr/+/state", "ddr/#", false],
    ["ddr/+/state", "ddr/+/+", false],
    ["ddr/+/state", "ddr/ddr/state/x", false],
    ["ddr/+/state", "ddr/state", false],
    ["ddr/+/presence/+", "ddr/ddr/presence/+", true],
    ["ddr/+/presence/cleaner", "ddr/ddr/presence/+", false],
    ["ddr/#", "ddr/a/b/c", true],
    ["ddr/#", "ddr/+/#", true],
    ["#", "$SYS/#", false],
    ["+/#", "$SYS/broker/uptime", false],
    ["ddr/sensors/clock", "#", false],
    ["ddr/sensors/clock", "ddr/sensors/clock", true],
  ] as const)("%s covers %s: %s", (allowed, requested, expected) => {
    expect(filterCovers(allowed, requested)).toBe(expected);
  });
});

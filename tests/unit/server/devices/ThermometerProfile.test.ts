import { describe, expect, it } from "vitest";
import {
  constantProfile,
  csvProfile,
  parseTemperatureCsv,
  rampProfile,
  TemperatureCsvError,
} from "../../../../server/devices/ThermometerProfile.js";

describe("thermometer profiles", () => {
  it("constant stays put", () => {
    const p = constantProfile(21.5);
    expect([0, 60_000, 86_400_000].map((t) => p.valueAt(t))).toEqual([21.5, 21.5, 21.5]);
  });

  it.each([
    [0, 21.5],
    [60_000, 22],
    [600_000, 26.5],
    [6_000_000, 71.5],
    [60_000_000, 100],
  ])("ramp +0.5 °C/min from 21.5: at %i ms, %f °C (held at the sensor's range)", (t, v) => {
    expect(rampProfile(21.5, 0.5).valueAt(t)).toBeCloseTo(v, 9);
  });

  it("a negative ramp cools down to -60 at most", () => {
    expect(rampProfile(20, -1).valueAt(10 * 60_000)).toBe(10);
    expect(rampProfile(20, -1).valueAt(1000 * 60_000)).toBe(-60);
  });

  it("csv goes through its points, linear in between, flat outside", () => {
    const p = csvProfile([
      { at: 10_000, celsius: 20 },
      { at: 20_000, celsius: 30 },
      { at: 40_000, celsius: 10 },
    ]);
    expect([0, 10_000, 15_000, 20_000, 30_000, 40_000, 99_000].map((t) => p.valueAt(t))).toEqual([
      20, 20, 25, 30, 20, 10, 10,
    ]);
  });
});

describe("parseTemperatureCsv", () => {
  it("reads seconds,celsius lines with a header, comments and blank lines", () => {
    const text = "seconds,celsius\n# a warm afternoon\n0, 21.5\n\n600,23\r\n1200;26\n";
    expect(parseTemperatureCsv(text, "t.csv")).toEqual([
      { at: 0, celsius: 21.5 },
      { at: 600_000, celsius: 23 },
      { at: 1_200_000, celsius: 26 },
    ]);
  });

  it.each([
    ["0,21\n0,22", /^t\.csv:2: seconds: must be after the previous line's 0$/],
    ["0,21\n10,300", /^t\.csv:2: celsius: must be -60\.\.100 \(got "300"\)$/],
    ["0,21\n-5,20", /^t\.csv:2: seconds: must be a number >= 0/],
    ["0,21,3", /^t\.csv:1: must be "seconds,celsius"/],
    ["0,21\nten,20", /^t\.csv:2: seconds: must be a number/],
    ["0,warm", /^t\.csv:1: celsius: must be/],
    ["# nothing\n", /^t\.csv: has no "seconds,celsius" line$/],
  ])("refuses %j naming the line and why", (text, message) => {
    expect(() => parseTemperatureCsv(text, "t.csv")).toThrow(TemperatureCsvError);
    expect(() => parseTemperatureCsv(text, "t.csv")).toThrow(message);
  });
});

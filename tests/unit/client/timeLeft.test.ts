import { describe, expect, it } from "vitest";
import { estimateTimeLeft, type TimeLeftInput } from "../../../client/src/timeLeft.js";

/** 4×4 room, robot at (0,3), end-point at (3,3); 60 s since START, 20 moves. */
const at = (over: Partial<TimeLeftInput>): TimeLeftInput => ({
  phase: "cleaning",
  progress: 0.5,
  map: ["1111", "1111", "0000", "0000"],
  moves: 20,
  startedAt: 1_000,
  ts: 61_000,
  pose: { col: 0, row: 3, facing: "e" },
  end: { col: 3, row: 3 },
  ...over,
});

describe("estimateTimeLeft", () => {
  it("prices what remains at the pace per new tile, plus the way to the end-point", () => {
    // 8 cleaned of 16 known: 8 left at 60 s / 7 tiles entered, and 3 tiles to the end at 3 s a move
    expect(estimateTimeLeft(at({}))).toBeCloseTo(8 * (60_000 / 7) + 3 * 3_000, 6);
  });

  it("counts only tiles known to be reachable: an obstacle found shortens the rest", () => {
    // 8 cleaned, 12 known (four tiles found blocked): 4 left
    const blocked = at({ progress: 8 / 12, map: ["1111", "1111", "xxxx", "0000"] });
    expect(estimateTimeLeft(blocked)).toBeCloseTo(4 * (60_000 / 7) + 3 * 3_000, 6);
  });

  it("returning: only the way to the end-point", () => {
    expect(estimateTimeLeft(at({ phase: "returning", progress: 1 }))).toBe(9_000);
  });

  it("says nothing (estimating…) before the run has a pace, and nothing when no run goes on", () => {
    expect(estimateTimeLeft(at({ map: ["1110", "0000", "0000", "0000"], progress: 3 / 16 }))).toBeNull();
    expect(estimateTimeLeft(at({ moves: 0 }))).toBeNull();
    expect(estimateTimeLeft(at({ ts: 1_000 }))).toBeNull();
    expect(estimateTimeLeft(at({ phase: "done" }))).toBeNull();
    expect(estimateTimeLeft(at({ phase: "idle", startedAt: null }))).toBeNull();
  });
});

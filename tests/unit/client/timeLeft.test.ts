import { describe, expect, it } from "vitest";
import { estimateTimeLeft, type TimeLeftInput } from "../../../client/src/timeLeft.js";
import { TILE_MS, TURN_MS } from "../../../shared/robot.js";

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

// 8 tiles cleaned: 7 moves onto a new tile, the 13 others priced between a translation and a turn
const DRIVEN = 7 * TILE_MS + 13 * ((TILE_MS + TURN_MS) / 2);
const WAITED = 60_000 - DRIVEN;
// the way to the end-point: 3 tiles at the driving time per move
const TO_END = 3 * (DRIVEN / 20);

describe("estimateTimeLeft", () => {
  it("prices what remains at the driving time per new tile, plus the way to the end-point", () => {
    // 8 cleaned of 16 known: 8 left; the 60 s less the driving were waits, none of which is to come
    expect(estimateTimeLeft(at({}))).toBeCloseTo(8 * (DRIVEN / 7) + TO_END, 6);
  });

  it("counts only tiles known to be reachable: an obstacle found shortens the rest", () => {
    // 8 cleaned, 12 known (four tiles found blocked, settled: no wait to come for them): 4 left
    const blocked = at({ progress: 8 / 12, map: ["1111", "1111", "xxxx", "0000"] });
    expect(estimateTimeLeft(blocked)).toBeCloseTo(4 * (DRIVEN / 7) + TO_END, 6);
  });

  it("adds a wait per object still suspected, as long as each settled object was waited for", () => {
    // one object settled (x), one suspected (t) whose rechecks are still to come; 14 known, 6 left
    const suspect = at({ progress: 8 / 14, map: ["1111", "1111", "x0t0", "0000"] });
    expect(estimateTimeLeft(suspect)).toBeCloseTo(6 * (DRIVEN / 7) + TO_END + WAITED, 6);
    // two settled: the waits so far were half as long per object; a p tile (re-checked next) still pending
    const two = at({ progress: 8 / 13, map: ["1111", "1111", "x0p0", "000x"] });
    expect(estimateTimeLeft(two)).toBeCloseTo(5 * (DRIVEN / 7) + TO_END + WAITED / 2, 6);
    // none settled yet: the wait for the one met lasts at least as long as the waiting so far
    const first = at({ progress: 8 / 15, map: ["1111", "1111", "00t0", "0000"] });
    expect(estimateTimeLeft(first)).toBeCloseTo(7 * (DRIVEN / 7) + TO_END + WAITED, 6);
  });

  it("never counts more driving than the time elapsed", () => {
    // 20 moves in 5 s cannot all have taken their full time: all of it was driving, no wait
    expect(
      estimateTimeLeft(at({ ts: 6_000, map: ["1111", "1111", "00t0", "0000"], progress: 8 / 15 })),
    ).toBeCloseTo(7 * (5_000 / 7) + 3 * (5_000 / 20), 6);
  });

  it("returning: only the way to the end-point, at the driving time per move", () => {
    expect(estimateTimeLeft(at({ phase: "returning", progress: 1 }))).toBeCloseTo(TO_END, 6);
  });

  it("says nothing (estimating…) before the run has a pace, and nothing when no run goes on", () => {
    expect(estimateTimeLeft(at({ map: ["1110", "0000", "0000", "0000"], progress: 3 / 16 }))).toBeNull();
    expect(estimateTimeLeft(at({ moves: 0 }))).toBeNull();
    expect(estimateTimeLeft(at({ ts: 1_000 }))).toBeNull();
    expect(estimateTimeLeft(at({ phase: "done" }))).toBeNull();
    expect(estimateTimeLeft(at({ phase: "idle", startedAt: null }))).toBeNull();
  });
});

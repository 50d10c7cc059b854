import { describe, expect, it } from "vitest";
import { lowerBound, type CoverageRoom } from "../../../../../server/cleaner/planner/lowerBound.js";
import { coverageOptimum } from "../../../../tools/coverageOptimum.js";
import { exhaustiveOptimum } from "./exhaustiveCoverage.js";
import { tinyRooms } from "./tinyRooms.js";

// The MILP reference (HiGHS) is judged by the exhaustive search where both can run, and the bound by the
// MILP on a room too big for the exhaustive search. No figure here depends on how fast the solver is.
describe("coverageOptimum: the exact optimum from a MILP solver (docs/performance.md)", () => {
  it("equals the exhaustive optimum on 8 tiny seeded rooms, and the bound is never above it", async () => {
    for (const room of tinyRooms(8, 1307)) {
      const opt = await coverageOptimum(room);
      expect(opt.exact, JSON.stringify(room)).toBe(true);
      expect(opt.moves, JSON.stringify(room)).toBe(exhaustiveOptimum(room));
      expect(opt.lpRelaxation).toBeLessThanOrEqual(opt.moves + 1e-6);
      expect(opt.greedy).toBeGreaterThanOrEqual(opt.moves);
      expect(lowerBound(room).moves).toBeLessThanOrEqual(opt.moves);
    }
    // the solver has no time limit here, so a busy machine only makes this slower
  }, 300_000);

  it("proves the optimum of a furnished 5×4 room beyond the exhaustive search's reach, at or above the bound", async () => {
    // 17 tiles (the exhaustive search stops at 14); a table in the middle and a plant by the wall
    const room: CoverageRoom = {
      tiles: ["11111", "1xx11", "11111", "1111x"],
      start: { col: 0, row: 0, facing: "s" },
      end: { col: 3, row: 3 },
    };
    const opt = await coverageOptimum(room);
    expect(opt.exact).toBe(true);
    expect(lowerBound(room).moves).toBeLessThanOrEqual(opt.moves);
    // 25, confirmed once by the exhaustive search with its limit raised to 17 tiles (8.9 M states, too
    // slow to run in every test); the bound says 20 here, 5 moves short: what the MILP adds
    expect(opt.moves).toBe(25);
    expect(opt.moves).toBeLessThanOrEqual(opt.greedy);
  }, 300_000);
});

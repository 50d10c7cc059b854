import { describe, expect, it } from "vitest";
import { firstRunFloor } from "../../../../../server/cleaner/planner/firstRunFloor.js";
import type { CoverageRoom } from "../../../../../server/cleaner/planner/lowerBound.js";
import { exhaustiveOptimum } from "./exhaustiveCoverage.js";
import { tinyRooms } from "./tinyRooms.js";

/** The floor of a room where the proof says it is tight: it equals the exhaustive optimum there. */
function tightFloor(room: CoverageRoom): ReturnType<typeof firstRunFloor> {
  const floor = firstRunFloor(room);
  expect(exhaustiveOptimum(room, { bumps: true })).toBe(floor.moves);
  return floor;
}

describe("firstRunFloor (docs/performance.md, the first-run floor)", () => {
  it("is never above the exact optimum of enter-every-tile-and-bump-every-blocked-one on 240 tiny rooms", () => {
    // two furniture densities: the denser one makes corridors, whose walls force lanes of their own
    const rooms = [...tinyRooms(120, 20181318), ...tinyRooms(120, 20181319, 0.4)];
    let equal = 0;
    let aboveBound = 0;
    for (const room of rooms) {
      const floor = firstRunFloor(room);
      const best = exhaustiveOptimum(room, { bumps: true });
      expect(floor.moves, JSON.stringify(room)).toBeLessThanOrEqual(best);
      // the floor is the bound plus a move per blocked tile next to the room, at least
      expect(floor.moves).toBeGreaterThanOrEqual(floor.bound.moves + floor.bumps);
      if (floor.moves === best) equal++;
      if (floor.turns > floor.bound.turns) aboveBound++;
    }
    // how tight it is on tiny rooms (142 of 240 today; the bound plus one move per bump alone meets it on 104)
    expect(equal).toBeGreaterThan(130);
    // the lanes that must point at blocked tiles add turns in many rooms
    expect(aboveBound).toBeGreaterThan(50);
  }, 15_000);

  it("is the bound in a room with no furniture: nothing to bump", () => {
    const room: CoverageRoom = {
      tiles: ["111", "111"],
      start: { col: 0, row: 0, facing: "e" },
      end: { col: 0, row: 1 },
    };
    const floor = tightFloor(room);
    expect(floor).toMatchObject({ bumps: 0, moves: floor.bound.moves });
  });

  it("is exact on a corridor with furniture at both ends: one bump backward, two steps, one bump forward", () => {
    const room: CoverageRoom = {
      tiles: ["x111x"],
      start: { col: 1, row: 0, facing: "e" },
      end: { col: 3, row: 0 },
    };
    expect(tightFloor(room)).toMatchObject({ bumps: 2, turns: 0, moves: 4 });
  });

  it("turns for a tile boxed in on all four sides: both of its lanes must be driven", () => {
    const room: CoverageRoom = {
      tiles: [".x.", "x1x", ".x."],
      start: { col: 1, row: 1, facing: "n" },
      end: { col: 1, row: 1 },
    };
    // bump ahead, bump behind, turn, bump ahead, bump behind
    expect(tightFloor(room)).toMatchObject({ bumps: 4, turns: 1, moves: 5 });
  });

  it("is exact on a corridor walled in on both sides: each tile is a column lane of its own", () => {
    // three tiles between two rows of furniture: a turn to the wall and back at every tile
    const room: CoverageRoom = {
      tiles: ["xxxxx", "x111x", "xxxxx"],
      start: { col: 1, row: 1, facing: "e" },
      end: { col: 3, row: 1 },
    };
    const floor = tightFloor(room);
    expect(floor).toMatchObject({ bumps: 8, forcedLanes: 3, turns: 5, moves: 15 });
    expect(floor.bound.moves + floor.bumps).toBe(10);
  });

  it("lets a start that faces furniture on both sides bump it before its first turn", () => {
    // the start's first phase is its own tile along its facing: it tries (0,0) and (0,2) without a turn
    const room: CoverageRoom = {
      tiles: ["x..", "111", "x.."],
      start: { col: 0, row: 1, facing: "s" },
      end: { col: 2, row: 1 },
    };
    expect(tightFloor(room).bound.startTurn).toBe(1);
  });
});

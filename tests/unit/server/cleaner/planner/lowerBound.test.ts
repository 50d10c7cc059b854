import { describe, expect, it } from "vitest";
import { lowerBound, type CoverageRoom } from "../../../../../server/cleaner/planner/lowerBound.js";
import { exhaustiveOptimum } from "./exhaustiveCoverage.js";
import { tinyRooms } from "./tinyRooms.js";

function empty(cols: number, rows: number): string[] {
  return Array.from({ length: rows }, () => "1".repeat(cols));
}

describe("lowerBound (docs/performance.md, the lower bound)", () => {
  it("is never above the exact optimum on 240 tiny seeded rooms, and meets it on most", () => {
    const rooms = tinyRooms(240, 20181307);
    let equal = 0;
    for (const room of rooms) {
      const bound = lowerBound(room).moves;
      const best = exhaustiveOptimum(room);
      expect(bound, JSON.stringify(room)).toBeLessThanOrEqual(best);
      if (bound === best) equal++;
    }
    // a figure that says how tight the bound is on tiny rooms; the test fails if a change loosens it
    expect(equal / rooms.length).toBeGreaterThan(0.6);
  });

  it("is exact on empty rooms swept in lanes along the long side that end where the lanes end", () => {
    for (const [cols, rows] of [
      [1, 4],
      [2, 3],
      [3, 3],
      [4, 2],
      [3, 4],
    ] as const) {
      // lanes along the longer axis, from the corner (0,0): the last lane ends at `end`
      const alongRows = cols >= rows;
      const lanes = alongRows ? rows : cols;
      const far = lanes % 2 === 1;
      const end = alongRows
        ? { col: far ? cols - 1 : 0, row: rows - 1 }
        : { col: cols - 1, row: far ? rows - 1 : 0 };
      const room: CoverageRoom = {
        tiles: empty(cols, rows),
        start: { col: 0, row: 0, facing: alongRows ? "e" : "s" },
        end,
      };
      const bound = lowerBound(room);
      expect(bound.moves).toBe(cols * rows - 1 + 2 * (lanes - 1));
      expect(exhaustiveOptimum(room)).toBe(bound.moves);
    }
  });

  it("counts the way back: a corridor entered in the middle is driven out to its near end first", () => {
    const room: CoverageRoom = {
      tiles: ["11111"],
      start: { col: 2, row: 0, facing: "e" },
      end: { col: 4, row: 0 },
    };
    expect(lowerBound(room)).toMatchObject({ translations: 6, turns: 0, moves: 6 });
    expect(exhaustiveOptimum(room)).toBe(6);
  });

  it("counts the colours: 5 black and 4 white tiles from a black corner to a white end need 9 translations", () => {
    const room: CoverageRoom = {
      tiles: empty(3, 3),
      start: { col: 0, row: 0, facing: "e" },
      end: { col: 1, row: 0 },
    };
    expect(lowerBound(room)).toMatchObject({ tiles: 9, deadEnds: 0, translations: 9 });
    expect(exhaustiveOptimum(room)).toBeGreaterThanOrEqual(lowerBound(room).moves);
  });

  it("counts a dead-end corridor once in and once out: its tiles and its junction are entered twice", () => {
    // a 2×2 block with a 3-tile corridor hanging off (1,1) to the right
    const room: CoverageRoom = {
      tiles: ["11...", "11111"],
      start: { col: 0, row: 0, facing: "s" },
      end: { col: 0, row: 1 },
    };
    const bound = lowerBound(room);
    expect(bound.deadEnds).toBe(3);
    expect(bound.translations).toBe(7 - 1 + 3);
    expect(exhaustiveOptimum(room)).toBeGreaterThanOrEqual(bound.moves);
  });

  it("adds the turn a start facing a wall on both sides needs, and is exact on an L corridor", () => {
    const room: CoverageRoom = {
      tiles: ["1..", "1..", "111"],
      start: { col: 0, row: 0, facing: "e" },
      end: { col: 2, row: 2 },
    };
    expect(lowerBound(room)).toMatchObject({ startTurn: 1, matching: 2, turns: 2, moves: 6 });
    expect(exhaustiveOptimum(room)).toBe(6);
  });

  it("takes a cross of lanes around a pillar as a biclique: 2 × (k − 1) turns", () => {
    // 5×5 with a pillar in the middle: rows 0,1,3,4 and columns 0,1,3,4 all cross on free tiles
    const tiles = ["11111", "11111", "11.11", "11111", "11111"];
    const bound = lowerBound({ tiles, start: { col: 0, row: 0, facing: "e" }, end: { col: 4, row: 4 } });
    expect(bound.biclique).toBe(4);
    expect(bound.turns).toBe(6);
  });

  it("refuses a start that is not a tile to clean", () => {
    expect(() =>
      lowerBound({ tiles: ["1x"], start: { col: 1, row: 0, facing: "e" }, end: { col: 0, row: 0 } }),
    ).toThrow(/start \(1,0\) is not one of the tiles/);
  });
});

import { describe, expect, it } from "vitest";
import type { Cell } from "../../../../../shared/tiles.js";
import {
  firstRunFloor,
  nameBlindFloor,
  type FloorRoom,
} from "../../../../../server/cleaner/planner/firstRunFloor.js";
import { exhaustiveOptimum } from "./exhaustiveCoverage.js";
import { tinyFurnishedRooms } from "./tinyFurnishedRooms.js";
import { tinyRooms } from "./tinyRooms.js";

/** The tiles of the box from (c0, r0) to (c1, r1), both included: one object. */
function box(c0: number, r0: number, c1: number, r1: number): Cell[] {
  const out: Cell[] = [];
  for (let row = r0; row <= r1; row++) for (let col = c0; col <= c1; col++) out.push({ col, row });
  return out;
}

/** The floor of a room where the proof says it is tight: it equals the optimum of what names allow. */
function tightFloor(room: FloorRoom): ReturnType<typeof firstRunFloor> {
  const floor = firstRunFloor(room);
  expect(exhaustiveOptimum(room, { objects: room.objects })).toBe(floor.moves);
  return floor;
}

describe("firstRunFloor (docs/performance.md, the first-run floor)", () => {
  it("is never above the exact optimum of what unique names allow on 300 tiny furnished rooms", () => {
    // up to 4 boxes, and up to 7 (denser, more of them overlapping on a tile)
    const rooms = [...tinyFurnishedRooms(150, 20181320), ...tinyFurnishedRooms(150, 20181321, 7)];
    let equal = 0;
    let aboveBound = 0;
    let namesHelp = 0;
    let shared = 0;
    for (const room of rooms) {
      const floor = firstRunFloor(room);
      const best = exhaustiveOptimum(room, { objects: room.objects });
      expect(floor.moves, JSON.stringify(room)).toBeLessThanOrEqual(best);
      expect(floor.moves).toBe(floor.bound.translations + floor.turns + floor.bumps);
      expect(floor.turns).toBeGreaterThanOrEqual(floor.bound.turns);
      expect(floor.bumps).toBeGreaterThanOrEqual(floor.forced);
      expect(floor.bumps).toBeLessThanOrEqual(floor.edge);
      if (floor.moves === best) equal++;
      if (floor.turns > floor.bound.turns) aboveBound++;
      // a run that reads the names beats the floor of runs that do not
      if (best < nameBlindFloor(room).moves) namesHelp++;
      const blockers = room.objects.flat().map((t) => `${t.col},${t.row}`);
      if (new Set(blockers).size < blockers.length) shared++;
    }
    // how tight it is on tiny rooms (179 of 300 today; the bound alone meets the optimum on 68, the bound
    // plus the failed moves on 107)
    expect(equal).toBeGreaterThan(165);
    // the lanes that must point at what must be tried add turns in many rooms (114 today)
    expect(aboveBound).toBeGreaterThan(100);
    // the reference is not the name-blind one: in many rooms names save moves (34 today)
    expect(namesHelp).toBeGreaterThan(25);
    // and many rooms have tiles two objects block (105 today)
    expect(shared).toBeGreaterThan(90);
  }, 20_000);

  it("is the name-blind floor for a room of one-tile objects, and that is never above its own optimum", () => {
    // the floor of runs that ignore names: every tile next to the room tried (240 rooms, 142 equal)
    const rooms = [...tinyRooms(120, 20181318), ...tinyRooms(120, 20181319, 0.4)];
    let equal = 0;
    for (const room of rooms) {
      const blind = nameBlindFloor(room);
      const best = exhaustiveOptimum(room, { bumps: true });
      expect(blind.moves, JSON.stringify(room)).toBeLessThanOrEqual(best);
      if (blind.moves === best) equal++;
      // with a name for every tile, a run learns nothing from names: both floors agree
      const objects = room.tiles.flatMap((line, row) => [...line].map((_, col) => [{ col, row }]));
      const own = objects.filter(([t]) => room.tiles[t?.row ?? 0]?.[t?.col ?? 0] !== "1");
      expect(firstRunFloor({ ...room, objects: own })).toEqual(blind);
    }
    expect(equal).toBeGreaterThan(130);
  }, 20_000);

  it("is the bound in a room with no furniture: nothing to bump", () => {
    const room: FloorRoom = {
      tiles: ["111", "111"],
      start: { col: 0, row: 0, facing: "e" },
      end: { col: 0, row: 1 },
      objects: [],
    };
    const floor = tightFloor(room);
    expect(floor).toMatchObject({ bumps: 0, moves: floor.bound.moves });
  });

  it("is exact on a corridor with furniture at both ends: one bump backward, two steps, one bump forward", () => {
    const room: FloorRoom = {
      tiles: ["x111x"],
      start: { col: 1, row: 0, facing: "e" },
      end: { col: 3, row: 0 },
      objects: [box(0, 0, 0, 0), box(4, 0, 4, 0)],
    };
    expect(tightFloor(room)).toMatchObject({ bumps: 2, turns: 0, moves: 4 });
  });

  it("turns for a tile boxed in by four objects: both of its lanes must be driven", () => {
    const room: FloorRoom = {
      tiles: [".x.", "x1x", ".x."],
      start: { col: 1, row: 1, facing: "n" },
      end: { col: 1, row: 1 },
      objects: [box(1, 0, 1, 0), box(0, 1, 0, 1), box(2, 1, 2, 1), box(1, 2, 1, 2)],
    };
    // bump ahead, bump behind, turn, bump ahead, bump behind
    expect(tightFloor(room)).toMatchObject({ bumps: 4, turns: 1, moves: 5 });
  });

  it("bumps a table along a lane at its two ends only: the name says the middle is the same table", () => {
    const room: FloorRoom = {
      tiles: ["111", "xxx"],
      start: { col: 0, row: 0, facing: "e" },
      end: { col: 2, row: 0 },
      objects: [box(0, 1, 2, 1)],
    };
    // turn, bump the left end, turn, two steps, turn, bump the right end
    expect(tightFloor(room)).toMatchObject({
      edge: 3,
      bumps: 2,
      forced: 2,
      forcedLanes: 2,
      turns: 3,
      moves: 7,
    });
    // a run that ignores the name must bump the middle too, from a lane of its own
    expect(nameBlindFloor(room)).toMatchObject({ bumps: 3, turns: 5, moves: 10 });
    expect(exhaustiveOptimum(room, { bumps: true })).toBe(10);
  });

  it("is exact on a corridor between two long objects: their ends, each from a column lane of its own", () => {
    const room: FloorRoom = {
      tiles: ["xxxxx", "x111x", "xxxxx"],
      start: { col: 1, row: 1, facing: "e" },
      end: { col: 3, row: 1 },
      objects: [box(0, 0, 4, 0), box(0, 2, 4, 2), box(0, 1, 0, 1), box(4, 1, 4, 1)],
    };
    expect(tightFloor(room)).toMatchObject({ edge: 8, bumps: 6, forcedLanes: 2, turns: 3, moves: 11 });
    // with a name per tile, every tile is a column lane of its own: 15
    expect(nameBlindFloor(room)).toMatchObject({ bumps: 8, forcedLanes: 3, turns: 5, moves: 15 });
  });

  it("tries the tile two overlapping tables share: no other try of either spans it", () => {
    // A on (0..2, 1), B on (2..3, 1): both block (2,1), the end of each beyond the other's reach
    const room: FloorRoom = {
      tiles: ["1111", "xxxx"],
      start: { col: 0, row: 0, facing: "s" },
      end: { col: 3, row: 0 },
      objects: [box(0, 1, 2, 1), box(2, 1, 3, 1)],
    };
    // A's left end, the shared tile (which spans A's middle), B's right end; each from a lane of its own
    expect(tightFloor(room)).toMatchObject({ edge: 4, bumps: 3, forced: 3, forcedLanes: 3 });
  });

  it("searches every set of tries where objects overlap: two objects on the same two tiles need both tried", () => {
    // neither tile is one object's own, so no reach asks for it; but a lone try spans only itself
    const room: FloorRoom = {
      tiles: ["11", "xx"],
      start: { col: 0, row: 0, facing: "s" },
      end: { col: 1, row: 0 },
      objects: [box(0, 1, 1, 1), box(0, 1, 1, 1)],
    };
    // bump, turn, step, turn, bump
    expect(tightFloor(room)).toMatchObject({ bumps: 2, forced: 2, forcedLanes: 2, turns: 2, moves: 5 });
  });

  it("needs two tries for a box open on all sides, and forces neither corner", () => {
    // the 2x2 table in a ring of floor: two opposite corners span it, either pair
    const room: FloorRoom = {
      tiles: ["1111", "1xx1", "1xx1", "1111"],
      start: { col: 0, row: 0, facing: "e" },
      end: { col: 0, row: 1 },
      objects: [box(1, 1, 2, 2)],
    };
    const floor = firstRunFloor(room);
    expect(floor).toMatchObject({ edge: 4, bumps: 2, forced: 0, turns: floor.bound.turns });
    expect(floor.moves).toBeLessThanOrEqual(exhaustiveOptimum(room, { objects: room.objects }));
  });

  it("lets a start that faces furniture on both sides bump it before its first turn", () => {
    // the start's first phase is its own tile along its facing: it tries (0,0) and (0,2) without a turn
    const room: FloorRoom = {
      tiles: ["x..", "111", "x.."],
      start: { col: 0, row: 1, facing: "s" },
      end: { col: 2, row: 1 },
      objects: [box(0, 0, 2, 0), box(0, 2, 2, 2)],
    };
    expect(tightFloor(room).bound.startTurn).toBe(1);
  });

  it("refuses a room where a tile next to the tiles to clean has no object blocking it", () => {
    const room: FloorRoom = {
      tiles: ["11x"],
      start: { col: 0, row: 0, facing: "e" },
      end: { col: 1, row: 0 },
      objects: [],
    };
    expect(() => firstRunFloor(room)).toThrow(
      "tile (2,0) is next to a tile to clean but no object blocks it",
    );
  });
});

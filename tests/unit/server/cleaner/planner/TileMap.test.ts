import { describe, expect, it } from "vitest";
import type { TileState } from "../../../../../shared/tiles.js";
import { TileMap } from "../../../../../server/cleaner/planner/TileMap.js";

const one = (s: TileState) => TileMap.fromRows([s]);
const cell = { col: 0, row: 0 };

describe("TileMap", () => {
  // report §2.2.1 and §4.1: visit/1, obstacle/1, recheck/1; suspect is our "one more chance"
  const transitions: Array<[TileState, TileState, TileState, TileState, TileState]> = [
    // state, visit, obstacle, suspect, recheck
    ["0", "1", "t", "t", "0"],
    ["1", "1", "t", "t", "1"],
    ["p", "1", "x", "t", "p"],
    ["t", "t", "t", "t", "p"],
    ["x", "x", "x", "x", "x"],
  ];
  it.each(transitions)("%s: visit → %s, obstacle → %s, suspect → %s, recheck → %s", (s, v, o, su, r) => {
    const map = one(s);
    expect(map.visit(cell).get(cell)).toBe(v);
    expect(map.obstacle(cell).get(cell)).toBe(o);
    expect(map.suspect(cell).get(cell)).toBe(su);
    expect(map.recheck(cell).get(cell)).toBe(r);
    expect(map.get(cell)).toBe(s); // never changed in place
  });

  // our object learning: confirm (a fixed object), unconfirm (its x turned out a moving one's), unknown
  // (an inferred tile of a box that moved)
  const learnt: Array<[TileState, TileState, TileState, TileState]> = [
    // state, confirm, unconfirm, unknown
    ["0", "x", "0", "0"],
    ["1", "x", "1", "1"],
    ["t", "x", "t", "0"],
    ["p", "x", "p", "0"],
    ["x", "x", "t", "0"],
  ];
  it.each(learnt)("%s: confirm → %s, unconfirm → %s, unknown → %s", (s, c, u, n) => {
    const map = one(s);
    expect(map.confirm(cell).get(cell)).toBe(c);
    expect(map.unconfirm(cell).get(cell)).toBe(u);
    expect(map.unknown(cell).get(cell)).toBe(n);
    expect(map.get(cell)).toBe(s);
  });

  it("rechecks every t at once, or those a predicate picks, leaving the other tiles alone", () => {
    const map = TileMap.fromRows(["t0t", "x1t"]);
    expect(map.recheckAll().toRows()).toEqual(["p0p", "x1p"]);
    expect(map.recheckWhere((i) => i !== 2).toRows()).toEqual(["p0t", "x1p"]);
    expect(map.recheckWhere(() => false)).toBe(map);
    expect(TileMap.fromRows(["01"]).recheckAll().toRows()).toEqual(["01"]);
  });

  it("is walkable on 0, 1 and p only, never outside the room", () => {
    const map = TileMap.fromRows(["01xtp"]);
    expect([0, 1, 2, 3, 4].map((col) => map.isWalkable({ col, row: 0 }))).toEqual([
      true,
      true,
      false,
      false,
      true,
    ]);
    expect(map.isWalkable({ col: -1, row: 0 })).toBe(false);
    expect(map.isWalkable({ col: 0, row: 1 })).toBe(false);
  });

  it("loads a saved map keeping only x, and saves only x and 0", () => {
    const loaded = TileMap.fromSaved(["0x1", "tpx"]);
    expect(loaded.toRows()).toEqual(["0x0", "00x"]);
    expect(TileMap.fromRows(["01xt", "p0x1"]).toSavedRows()).toEqual(["00x0", "00x0"]);
  });

  it("keeps rows, columns and counts straight", () => {
    const map = TileMap.fromRows(["01x", "tp0"]);
    expect([map.cols, map.rows, map.size]).toEqual([3, 2, 6]);
    expect(map.get({ col: 2, row: 0 })).toBe("x");
    expect(map.get({ col: 0, row: 1 })).toBe("t");
    expect(map.cellAt(4)).toEqual({ col: 1, row: 1 });
    expect(map.count("0")).toBe(2);
    expect(map.count("x")).toBe(1);
    expect(TileMap.empty(4, 2).toRows()).toEqual(["0000", "0000"]);
  });

  const invalid: Array<[string, () => TileMap]> = [
    ["no rows", () => TileMap.fromRows([])],
    ["ragged rows", () => TileMap.fromRows(["00", "0"])],
    ["an unknown tile state", () => TileMap.fromRows(["0a"])],
    ["zero columns", () => TileMap.empty(0, 3)],
    ["fractional size", () => TileMap.empty(2.5, 3)],
    ["cells that do not fit", () => TileMap.of(2, 2, "000")],
    ["a saved map with a bad tile", () => TileMap.fromSaved(["0?"])],
  ];
  it.each(invalid)("refuses %s", (_name, make) => {
    expect(make).toThrow(RangeError);
  });

  it("refuses tiles outside the map", () => {
    const map = TileMap.empty(2, 2);
    expect(() => map.get({ col: 2, row: 0 })).toThrow(/outside the 2×2 map/);
    expect(() => map.visit({ col: 0, row: -1 })).toThrow(RangeError);
  });
});

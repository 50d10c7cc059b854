import { describe, expect, it } from "vitest";
import { nearest } from "../../../../../server/cleaner/planner/nearest.js";
import { reachable } from "../../../../../server/cleaner/planner/reachable.js";
import { SearchScratch } from "../../../../../server/cleaner/planner/SearchScratch.js";
import { TileMap } from "../../../../../server/cleaner/planner/TileMap.js";
import { bruteForceCost, replay } from "./bruteForce.js";
import { seededRandom } from "../../../../helpers/seededRandom.js";

const ZERO = "0".charCodeAt(0);

describe("nearest (multi-target Dijkstra)", () => {
  it("ranks goals by path cost, turns included, not by distance", () => {
    // behind the robot: 1 tile but 2 turns first (cost 3); ahead: 2 tiles (cost 2)
    const map = TileMap.fromRows(["0110"]);
    const path = nearest(map, { col: 1, row: 0, facing: "e" }, (i, g) =>
      map.cells.charCodeAt(i) === ZERO ? g : Infinity,
    );
    expect(path?.cost).toBe(2);
    expect(path?.poses.at(-1)).toMatchObject({ col: 3, row: 0 });
  });

  it("lets a score penalty outrank a cheaper goal", () => {
    const map = TileMap.fromRows(["0110"]);
    const from = { col: 1, row: 0, facing: "e" as const };
    const path = nearest(map, from, (i, g) =>
      map.cells.charCodeAt(i) !== ZERO ? Infinity : i === 3 ? g + 5 : g,
    );
    expect(path?.poses.at(-1)).toMatchObject({ col: 0, row: 0 });
    expect(path?.cost).toBe(3);
  });

  it("never returns a goal the known map encloses", () => {
    // (2,0) is reachable round the walls; then a suspected obstacle (t) closes the only way
    const map = TileMap.fromRows(["1x0", "xx1", "111"]);
    const walled = TileMap.fromRows(["1x0", "xxt", "111"]);
    const isZero = (m: TileMap) => (i: number, g: number) => (m.cells.charCodeAt(i) === ZERO ? g : Infinity);
    expect(nearest(map, { col: 0, row: 2, facing: "e" }, isZero(map))?.poses.at(-1)).toMatchObject({
      col: 2,
      row: 0,
    });
    expect(nearest(walled, { col: 0, row: 2, facing: "e" }, isZero(walled))).toBeNull();
    expect(nearest(walled, { col: 0, row: 0, facing: "e" }, isZero(walled))).toBeNull();
  });

  it("agrees with brute force on 80 random maps", () => {
    const rnd = seededRandom(9);
    for (let k = 0; k < 80; k++) {
      const cols = 3 + Math.floor(rnd() * 5);
      const rows = 2 + Math.floor(rnd() * 4);
      const cells = Array.from({ length: rows }, () =>
        Array.from({ length: cols }, () => "1110px"[Math.floor(rnd() * 6)]).join(""),
      );
      const map = TileMap.fromRows(cells);
      const from = { col: Math.floor(rnd() * cols), row: Math.floor(rnd() * rows), facing: "n" as const };
      const path = nearest(map, from, (i, g) => (map.cells.charCodeAt(i) === ZERO ? g : Infinity));
      const expected = bruteForceCost(map, from, (c) => map.get(c) === "0");
      expect(path?.cost ?? null, cells.join("/")).toBe(expected);
      if (path) expect(replay(map, from, path)).toBe(expected);
    }
  });
});

describe("reachable (flood fill)", () => {
  it("marks what connects to the robot through walkable tiles", () => {
    const map = TileMap.fromRows(["0p0x0", "1xtx0", "00xx0"]);
    const mask = reachable(map, { col: 0, row: 0 });
    const rows = map.toRows().map((r, row) => [...r].map((_, col) => mask[row * map.cols + col]).join(""));
    expect(rows).toEqual(["11100", "10000", "11000"]);
  });

  it("takes its own notion of passable, and always counts the start", () => {
    const map = TileMap.fromRows(["tp0", "000"]);
    const strict = reachable(map, { col: 0, row: 0 }, (code) => code === ZERO);
    expect([...strict]).toEqual([1, 0, 1, 1, 1, 1]);
  });

  it("stops sooner, with the same goal, given a score no goal beyond a cost can beat (least)", () => {
    // every 0 but the one by the robot pays 2 more (as every goal but the end-point's neighbours does)
    const rows: string[] = Array.from({ length: 12 }, (_, r) =>
      r === 0 ? "1111111111110" : "1111111111111",
    );
    rows[11] = "0111111111111";
    const map = TileMap.fromRows(rows);
    const from = { col: 6, row: 6, facing: "n" as const };
    const score = (i: number, g: number) => (map.cells.charCodeAt(i) === ZERO ? g + 2 : Infinity);
    const scratch = new SearchScratch();
    const run = (least?: (g: number) => number) =>
      scratch.withSearch(map.size, (search) => {
        const state = search.run(map, from, score, null, { forward: 1, turn: 1 }, Infinity, least);
        return { state, expanded: search.expanded };
      });
    const plain = run();
    const bounded = run((g) => g + 2);
    expect(bounded.state).toBe(plain.state);
    expect(bounded.state).toBeGreaterThanOrEqual(0);
    expect(bounded.expanded).toBeLessThan(plain.expanded);
  });
});

import { describe, expect, it } from "vitest";
import type { Cell, Facing, Pose } from "../../../../../shared/tiles.js";
import { minAxisTurns, minTurns, plan } from "../../../../../server/cleaner/planner/astar.js";
import type { MoveCosts } from "../../../../../server/cleaner/planner/Path.js";
import { TileMap } from "../../../../../server/cleaner/planner/TileMap.js";
import { ALL_FACINGS, bruteForceCost, replay } from "./bruteForce.js";
import { seededRandom } from "../../../../helpers/seededRandom.js";

const at = (col: number, row: number, facing: Facing = "s"): Pose => ({ col, row, facing });

/** name, map rows, start pose, goal, the optimal cost with cost 1 per move (null: no path) */
const scenarios: Array<[string, string[], Pose, Cell, number | null]> = [
  ["straight ahead", ["000"], at(0, 0, "e"), { col: 2, row: 0 }, 2],
  ["behind: two turns first", ["000"], at(2, 0, "e"), { col: 0, row: 0 }, 4],
  ["around one obstacle", ["0x0", "000"], at(0, 0, "e"), { col: 2, row: 0 }, 7],
  ["already there", ["00"], at(1, 0, "n"), { col: 1, row: 0 }, 0],
  ["p is walkable", ["0p0"], at(0, 0, "e"), { col: 2, row: 0 }, 2],
  ["1 is walkable", ["010"], at(0, 0, "e"), { col: 2, row: 0 }, 2],
  ["t blocks", ["0t0"], at(0, 0, "e"), { col: 2, row: 0 }, null],
  ["x blocks", ["0x0"], at(0, 0, "e"), { col: 2, row: 0 }, null],
  ["walled off", ["00x0", "00x0", "xxx0"], at(0, 0, "s"), { col: 3, row: 0 }, null],
  ["goal is an obstacle", ["0x"], at(0, 0, "e"), { col: 1, row: 0 }, null],
  ["goal outside the room", ["00"], at(0, 0, "e"), { col: 5, row: 0 }, null],
  ["a detour beats a wall", ["00000", "0xxx0", "00000"], at(0, 1, "n"), { col: 4, row: 1 }, 8],
  ["zig-zag corridor", ["0x000", "0x0x0", "000x0"], at(0, 0, "s"), { col: 4, row: 0 }, 11],
  ["facing away in a corner", ["00", "00"], at(0, 0, "n"), { col: 1, row: 1 }, 4],
];

describe("plan (A* over tile and heading)", () => {
  it.each(scenarios)("%s", (_name, rows, from, goal, optimal) => {
    const map = TileMap.fromRows(rows);
    const path = plan(map, from, goal);
    expect(bruteForceCost(map, from, (c) => c.col === goal.col && c.row === goal.row)).toBe(optimal);
    if (optimal === null) {
      expect(path).toBeNull();
      return;
    }
    expect(path).not.toBeNull();
    expect(path!.cost).toBe(optimal);
    expect(replay(map, from, path!)).toBe(optimal);
    const end = path!.poses.at(-1) ?? from;
    expect({ col: end.col, row: end.row }).toEqual(goal);
  });

  const costTable: Array<[string, MoveCosts]> = [
    ["turns cost double", { forward: 1, turn: 2 }],
    ["forward costs double", { forward: 2, turn: 1 }],
    ["free turns", { forward: 1, turn: 0 }],
    ["fractional costs", { forward: 1.5, turn: 0.7 }],
    ["suspected tiles cost extra", { forward: 1, turn: 1, suspect: 3 }],
    ["backward over cleaned tiles", { forward: 1, turn: 1, backward: 1 }],
    ["backward, dearer onto 0 tiles", { forward: 1, turn: 1, suspect: 2, backward: 1, backwardUnknown: 1 }],
    [
      "backward dearer than forward, cheap turns",
      { forward: 1, turn: 0.5, backward: 1.5, backwardUnknown: 0 },
    ],
  ];

  it.each(costTable)("stays optimal on 60 random maps when %s", (_name, costs) => {
    const rnd = seededRandom(
      costs.forward * 100 + costs.turn * 10 + (costs.suspect ?? 0) + (costs.backward ?? 0) * 7,
    );
    for (let k = 0; k < 60; k++) {
      const cols = 3 + Math.floor(rnd() * 5);
      const rows = 2 + Math.floor(rnd() * 4);
      const cells = Array.from({ length: rows }, () =>
        Array.from({ length: cols }, () => "00001pxt"[Math.floor(rnd() * 8)]).join(""),
      );
      const map = TileMap.fromRows(cells);
      const from = at(Math.floor(rnd() * cols), Math.floor(rnd() * rows), ALL_FACINGS[k % 4]);
      const goal = { col: Math.floor(rnd() * cols), row: Math.floor(rnd() * rows) };
      const same = (c: Cell) => c.col === goal.col && c.row === goal.row;
      const expected = map.isWalkable(goal) || same(from) ? bruteForceCost(map, from, same, costs) : null;
      const path = plan(map, from, goal, costs);
      if (expected === null) expect(path, `map ${k}`).toBeNull();
      else {
        expect(path?.cost, `map ${k}: ${cells.join("/")}`).toBeCloseTo(expected, 9);
        expect(replay(map, from, path!, costs)).toBeCloseTo(expected, 9);
      }
    }
  });

  it("accepts a predicate goal: the nearest tile it accepts, by path cost", () => {
    const map = TileMap.fromRows(["1111", "1x11", "0110"]);
    const from = at(3, 0, "s");
    const path = plan(map, from, (c) => map.get(c) === "0");
    // (3,2) is 2 ahead; (0,2) would need turns and 5 forward moves
    expect(path?.cost).toBe(2);
    expect(path?.poses.at(-1)).toMatchObject({ col: 3, row: 2 });
  });

  it("never mutates its input map", () => {
    const rows = ["0p0t", "x010", "0000"];
    const map = TileMap.fromRows(rows);
    plan(map, at(0, 0, "e"), { col: 3, row: 2 });
    plan(map, at(0, 0, "e"), () => false);
    expect(map.toRows()).toEqual(rows);
  });

  it("refuses a start outside the map and bad costs", () => {
    const map = TileMap.empty(2, 2);
    expect(() => plan(map, at(5, 0), { col: 0, row: 0 })).toThrow(RangeError);
    expect(() => plan(map, at(0, 0), { col: 1, row: 1 }, { forward: 0, turn: 1 })).toThrow(/forward/);
    expect(() => plan(map, at(0, 0), { col: 1, row: 1 }, { forward: 1, turn: -1 })).toThrow(/turn/);
    expect(() => plan(map, at(0, 0), { col: 1, row: 1 }, { forward: 1, turn: 1, backward: 0 })).toThrow(
      /backward move/,
    );
    const badUnknown = { forward: 1, turn: 1, backward: 1, backwardUnknown: -1 };
    expect(() => plan(map, at(0, 0), { col: 1, row: 1 }, badUnknown)).toThrow(/unknown tile/);
  });

  it("drives backward only when it has a cost, and only onto cleaned tiles (0 too when allowed)", () => {
    // (0,0) is behind the robot: two turns and a move forward (cost 3), or one backward
    const cleaned = TileMap.fromRows(["111"]);
    const unknown = TileMap.fromRows(["011"]);
    const from = at(1, 0, "e");
    const goal = { col: 0, row: 0 };
    const turningRound = (p: ReturnType<typeof plan>) => [p?.cost, p?.moves.includes("s")];
    expect(turningRound(plan(cleaned, from, goal))).toEqual([3, false]);
    expect(plan(cleaned, from, goal, { forward: 1, turn: 1, backward: 1 })?.moves).toEqual(["s"]);
    expect(turningRound(plan(unknown, from, goal, { forward: 1, turn: 1, backward: 1 }))).toEqual([3, false]);
    const into = plan(unknown, from, goal, { forward: 1, turn: 1, backward: 1, backwardUnknown: 1 });
    expect([into?.moves, into?.cost, into?.poses]).toEqual([["s"], 2, [{ col: 0, row: 0, facing: "e" }]]);
    // never backward onto a suspect: it is re-checked head on
    const suspect = TileMap.fromRows(["p11"]);
    const costs = { forward: 1, turn: 1, backward: 1, backwardUnknown: 0 };
    expect(turningRound(plan(suspect, from, goal, costs))).toEqual([3, false]);
  });

  it("has a heuristic that never overestimates with backward moves (axis turns vs brute force)", () => {
    const map = TileMap.fromRows(Array<string>(5).fill("11111"));
    const costs = { forward: 1, turn: 1, backward: 1 };
    for (const f of ALL_FACINGS)
      for (let dc = -2; dc <= 2; dc++)
        for (let dr = -2; dr <= 2; dr++) {
          const from = at(2, 2, f);
          const exact = bruteForceCost(map, from, (c) => c.col === 2 + dc && c.row === 2 + dr, costs)!;
          const fi = ALL_FACINGS.indexOf(f);
          const estimate = Math.abs(dc) + Math.abs(dr) + minAxisTurns(fi, dc, dr);
          expect(estimate, `${f} ${dc},${dr}`).toBeLessThanOrEqual(exact);
          expect(plan(map, from, { col: 2 + dc, row: 2 + dr }, costs)?.cost).toBe(exact);
        }
  });

  it("has a heuristic that never overestimates (min turns vs brute force on an open floor)", () => {
    const map = TileMap.empty(5, 5);
    for (const f of ALL_FACINGS)
      for (let dc = -2; dc <= 2; dc++)
        for (let dr = -2; dr <= 2; dr++) {
          const from = at(2, 2, f);
          const exact = bruteForceCost(map, from, (c) => c.col === 2 + dc && c.row === 2 + dr)!;
          const fi = ALL_FACINGS.indexOf(f);
          expect(Math.abs(dc) + Math.abs(dr) + minTurns(fi, dc, dr), `${f} ${dc},${dr}`).toBeLessThanOrEqual(
            exact,
          );
        }
  });

  it("plans across a 200×200 room with furniture", () => {
    const rnd = seededRandom(200);
    const rows = Array.from({ length: 200 }, (_, r) =>
      Array.from({ length: 200 }, (_, c) => (r % 7 === 3 && c % 13 !== 5 && rnd() < 0.9 ? "x" : "0")).join(
        "",
      ),
    );
    const map = TileMap.fromRows(rows.map((r, i) => (i === 0 || i === 199 ? "0".repeat(200) : r)));
    const from = at(0, 0, "s");
    const path = plan(map, from, { col: 199, row: 199 });
    expect(path).not.toBeNull();
    expect(replay(map, from, path!)).toBe(path!.cost);
    expect(path!.poses.at(-1)).toMatchObject({ col: 199, row: 199 });
  });
});

import { describe, expect, it } from "vitest";
import { FACINGS, type Cell, type Facing, type Pose } from "../../../../../shared/tiles.js";
import { plan2018 } from "../../../../../server/cleaner/planner/astar2018.js";
import type { DriveMove } from "../../../../../server/cleaner/planner/Path.js";
import { TileMap } from "../../../../../server/cleaner/planner/TileMap.js";
import { bruteForceCost, replay } from "./bruteForce.js";
import { seededRandom } from "../../../../helpers/seededRandom.js";

/**
 * A literal, slow model of report §4's findMove/4, written from the report's steps, independent of the
 * heap-based production code: the open list is an array of paths (newest act first), kept sorted by
 * merging; the closed list an array of states.
 */
function listAstar2018(map: TileMap, from: Pose, goal: Cell): DriveMove[] | null {
  type Act = { pos: Pose; move: DriveMove | null };
  const h = (p: Cell) => Math.abs(p.col - goal.col) + Math.abs(p.row - goal.row);
  const f = (path: Act[]) => path.length - 1 + h(path[0]!.pos);
  const left = (d: Facing) => FACINGS[(FACINGS.indexOf(d) + 3) % 4]!;
  const right = (d: Facing) => FACINGS[(FACINGS.indexOf(d) + 1) % 4]!;
  const step: Record<Facing, [number, number]> = { n: [0, -1], e: [1, 0], s: [0, 1], w: [-1, 0] };
  // next/2: forward when the tile ahead is in the room and walkable, then rotate/2's left and right
  const next = (p: Pose): Act[] => {
    const out: Act[] = [];
    const [dc, dr] = step[p.facing];
    const ahead = { col: p.col + dc, row: p.row + dr };
    if (map.isWalkable(ahead)) out.push({ pos: { ...ahead, facing: p.facing }, move: "w" });
    out.push({ pos: { ...p, facing: left(p.facing) }, move: "a" });
    out.push({ pos: { ...p, facing: right(p.facing) }, move: "d" });
    return out;
  };
  let open: Act[][] = [[{ pos: from, move: null }]];
  let visited: Pose[] = [from];
  const same = (a: Pose, b: Pose) => a.col === b.col && a.row === b.row && a.facing === b.facing;
  while (open.length > 0) {
    const [best, ...rest] = open as [Act[], ...Act[][]];
    const head = best[0]!;
    if (head.pos.col === goal.col && head.pos.row === goal.row)
      return best
        .slice(0, -1)
        .reverse()
        .map((a) => a.move!);
    // filterVisited/4: a turn is dropped when its exact state was visited, a forward move when its tile was
    const fresh = next(head.pos).filter((a) =>
      a.move === "w"
        ? !visited.some((v) => v.col === a.pos.col && v.row === a.pos.row)
        : !visited.some((v) => same(v, a.pos)),
    );
    visited = [...fresh.map((a) => a.pos), ...visited];
    // sort/3 (insertSort): each one goes before the first of those already sorted with a heuristic >= its own
    const sorted: Act[] = [];
    for (const a of fresh) {
      const i = sorted.findIndex((b) => h(a.pos) <= h(b.pos));
      sorted.splice(i < 0 ? sorted.length : i, 0, a);
    }
    const paths = sorted.map((a) => [a, ...best]);
    // mergeSorted/4: the new path first while its f is <= the old one's
    const merged: Act[][] = [];
    let i = 0;
    let j = 0;
    while (i < paths.length && j < rest.length)
      merged.push(f(paths[i]!) <= f(rest[j]!) ? paths[i++]! : rest[j++]!);
    open = [...merged, ...paths.slice(i), ...rest.slice(j)];
  }
  return null;
}

const at = (col: number, row: number, facing: Facing): Pose => ({ col, row, facing });

describe("plan2018 (2018's A*, report §4)", () => {
  it("plans exactly the path of a literal model of findMove/4 on 400 random maps", () => {
    const rnd = seededRandom(2018);
    let compared = 0;
    for (let k = 0; k < 400; k++) {
      const cols = 2 + Math.floor(rnd() * 6);
      const rows = 2 + Math.floor(rnd() * 6);
      const cells = Array.from({ length: rows }, () =>
        Array.from({ length: cols }, () => "000001pxt"[Math.floor(rnd() * 9)]).join(""),
      );
      const map = TileMap.fromRows(cells);
      const from = at(Math.floor(rnd() * cols), Math.floor(rnd() * rows), FACINGS[k % 4]!);
      const goal = { col: Math.floor(rnd() * cols), row: Math.floor(rnd() * rows) };
      const expected = listAstar2018(map, from, goal);
      const path = plan2018(map, from, goal);
      expect(path?.moves ?? null, `map ${k}: ${cells.join("/")} from ${JSON.stringify(from)}`).toEqual(
        expected,
      );
      if (path) {
        compared++;
        expect(replay(map, from, path)).toBe(path.moves.length);
      }
    }
    expect(compared).toBeGreaterThan(200);
  });

  it("is not always optimal, as 2018's was not: states are closed when generated, tiles to forward moves", () => {
    const map = TileMap.fromRows(["00x0", "0000"]);
    const from = at(0, 0, "w");
    const goal = { col: 3, row: 0 };
    const path = plan2018(map, from, goal);
    expect(path?.moves.join("")).toBe("ddwdwawwaw");
    expect(listAstar2018(map, from, goal)?.join("")).toBe("ddwdwawwaw");
    // a, w to (0,1), a, w w w along row 1, a, w: the optimum is 8 moves
    expect(bruteForceCost(map, from, (c) => c.col === 3 && c.row === 0)).toBe(8);
  });

  it("turns right before left on a tie, and goes forward first when it brings the goal nearer", () => {
    // behind the robot: both turns are as good; sort/3 puts the later one, d, first
    expect(plan2018(TileMap.empty(3, 1), at(2, 0, "e"), { col: 0, row: 0 })?.moves).toEqual([
      "d",
      "d",
      "w",
      "w",
    ]);
    expect(plan2018(TileMap.empty(2, 2), at(0, 0, "e"), { col: 1, row: 1 })?.moves).toEqual(["w", "d", "w"]);
  });

  it("stops at the goal tile in any heading, finds no way through x and t, and never mutates its map", () => {
    const rows = ["0t0", "0x0", "000"];
    const map = TileMap.fromRows(rows);
    expect(plan2018(map, at(0, 0, "e"), { col: 2, row: 0 })?.moves).toEqual([
      "d",
      "w",
      "w",
      "a",
      "w",
      "w",
      "a",
      "w",
      "w",
    ]);
    expect(plan2018(TileMap.fromRows(["0x0", "xx0"]), at(0, 0, "e"), { col: 2, row: 0 })).toBeNull();
    expect(plan2018(map, at(0, 0, "e"), { col: 5, row: 0 })).toBeNull();
    expect(plan2018(map, at(0, 0, "e"), { col: 0, row: 0 })?.moves).toEqual([]);
    expect(map.toRows()).toEqual(rows);
  });
});

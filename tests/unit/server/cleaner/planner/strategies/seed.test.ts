import { describe, expect, it } from "vitest";
import { seedStrategy } from "../../../../../../server/cleaner/planner/strategies/seed.js";
import { TileMap } from "../../../../../../server/cleaner/planner/TileMap.js";
import { goalsInOrder, inputFor } from "./drive.js";

describe("seed strategy (2018, report §4)", () => {
  it("aims at the first 0 in creation order: column by column, top to bottom", () => {
    const map = TileMap.empty(3, 3).visit({ col: 0, row: 0 });
    const goals = goalsInOrder(seedStrategy, inputFor(map, { col: 0, row: 0, facing: "s" }));
    // after column 0 the goal is (1,0), the top of column 1, not the nearer (1,2): the path cleans column 1
    // on its way up, so the next goals are column 2's
    expect(goals).toEqual([
      { col: 0, row: 1 },
      { col: 0, row: 2 },
      { col: 1, row: 0 },
      { col: 2, row: 0 },
      { col: 2, row: 1 },
      { col: 2, row: 2 },
    ]);
  });

  it("takes the first p once no 0 is left, in the same order", () => {
    const map = TileMap.fromRows(["1p1", "p11"]);
    const out = seedStrategy.next(inputFor(map, { col: 2, row: 1, facing: "w" }));
    expect(out.decision).toMatchObject({ kind: "goal", goal: { col: 0, row: 1 } });
  });

  it("turns every t into p when only t tiles are left", () => {
    const map = TileMap.fromRows(["1t1", "11t"]);
    const out = seedStrategy.next(inputFor(map, { col: 0, row: 0, facing: "e" }));
    expect(out.map.toRows()).toEqual(["1p1", "11p"]);
    expect(out.decision).toMatchObject({ kind: "goal", goal: { col: 1, row: 0 } });
  });

  it("gives the rest up when its goal cannot be reached (overrideCleanStatus), even with reachable 0s left", () => {
    // the first 0, (1,0), is walled in by x; (2,2) could be cleaned but 2018 stopped cleaning
    const map = TileMap.fromRows(["x0x", "1x1", "110"]);
    const first = seedStrategy.next(inputFor(map, { col: 0, row: 2, facing: "e" }));
    expect(first.decision).toEqual({ kind: "done" });
    expect(first.memory.gaveUp).toBe(true);
    const again = seedStrategy.next({
      ...inputFor(map, { col: 0, row: 2, facing: "e" }),
      memory: first.memory,
    });
    expect(again.decision).toEqual({ kind: "done" });
  });

  it("rechecks t tiles before giving an unreachable goal up", () => {
    const map = TileMap.fromRows(["1t0", "11x"]);
    const out = seedStrategy.next(inputFor(map, { col: 0, row: 0, facing: "e" }));
    expect(out.map.toRows()).toEqual(["1p0", "11x"]);
    expect(out.decision).toMatchObject({ kind: "goal", goal: { col: 2, row: 0 } });
    expect(out.memory.gaveUp).toBe(false);
  });

  it("is done on a clean map", () => {
    expect(
      seedStrategy.next(inputFor(TileMap.fromRows(["11x", "x11"]), { col: 0, row: 0, facing: "e" })).decision,
    ).toEqual({
      kind: "done",
    });
  });
});

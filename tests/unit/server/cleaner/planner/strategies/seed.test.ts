import { describe, expect, it } from "vitest";
import { ObstacleLedger } from "../../../../../../server/cleaner/planner/ObstacleLedger.js";
import { seedStrategy as makeSeed } from "../../../../../../server/cleaner/planner/strategies/seed.js";
import { TileMap } from "../../../../../../server/cleaner/planner/TileMap.js";
import { goalsInOrder, inputFor } from "./drive.js";

const seedStrategy = makeSeed();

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

  it("takes the first p once no 0 is left, in the order the tiles were bumped (recheck/1 asserted them so)", () => {
    const map = TileMap.fromRows(["1p1", "p11"]);
    const pose = { col: 2, row: 1, facing: "w" as const };
    // no bump on record: creation order, (0,1) before (1,0)
    expect(seedStrategy.next(inputFor(map, pose)).decision).toMatchObject({ goal: { col: 0, row: 1 } });
    // (1,0) was bumped first
    const ledger = ObstacleLedger.empty(6, 3).record(1, false, 100).record(3, false, 200);
    const out = seedStrategy.next({ ...inputFor(map, pose), memory: { ledger, gaveUp: false } });
    expect(out.decision).toMatchObject({ kind: "goal", goal: { col: 1, row: 0 } });
  });

  it("turns every t into p when only t tiles are left", () => {
    const map = TileMap.fromRows(["1t1", "11t"]);
    const out = seedStrategy.next(inputFor(map, { col: 0, row: 0, facing: "e" }));
    expect(out.map.toRows()).toEqual(["1p1", "11p"]);
    expect(out.decision).toMatchObject({ kind: "goal", goal: { col: 1, row: 0 } });
  });

  it("skips a 0 it cannot reach for the next one in creation order (findMove fails, establishGoal backtracks)", () => {
    // the first 0, (1,0), is walled in by x; (2,2) can be cleaned
    const map = TileMap.fromRows(["x0x", "1x1", "110"]);
    const out = seedStrategy.next(inputFor(map, { col: 0, row: 2, facing: "e" }));
    expect(out.decision).toMatchObject({ kind: "goal", goal: { col: 2, row: 2 } });
    expect(out.memory.gaveUp).toBe(false);
  });

  it("gives the rest up (overrideCleanStatus) when no 0 or p can be reached, even after rechecking", () => {
    const map = TileMap.fromRows(["x0x", "1x1", "111"]);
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

  it("drives its plan to the end: the rest is remembered, and dropped when the robot is not where it expects", () => {
    const map = TileMap.fromRows(["100", "000"]);
    const pose = { col: 0, row: 0, facing: "n" as const };
    const first = seedStrategy.next(inputFor(map, pose));
    expect(first.decision).toMatchObject({ kind: "goal", goal: { col: 0, row: 1 } });
    const path = first.decision.kind === "goal" ? first.decision.path : null;
    expect(path?.moves).toEqual(["d", "d", "w"]);
    // after the first turn the remembered route goes on, with no new plan
    const turned = { ...pose, facing: "e" as const };
    expect(first.memory.route).toMatchObject({ from: turned, goal: { col: 0, row: 1 } });
    const second = seedStrategy.next({ ...inputFor(map, turned), memory: first.memory });
    expect(second.decision).toMatchObject({ path: { moves: ["d", "w"] } });
    // a robot elsewhere (a bump left it behind) plans afresh
    const elsewhere = seedStrategy.next({ ...inputFor(map, pose), memory: first.memory });
    expect(elsewhere.decision).toMatchObject({ path: { moves: ["d", "d", "w"] } });
  });

  it("is done on a clean map", () => {
    const out = seedStrategy.next(
      inputFor(TileMap.fromRows(["11x", "x11"]), { col: 0, row: 0, facing: "e" }),
    );
    expect(out.decision).toEqual({ kind: "done" });
  });
});

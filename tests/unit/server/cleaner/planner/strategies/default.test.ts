import { describe, expect, it } from "vitest";
import type { RoomInfo } from "../../../../../../shared/scene.js";
import type { Facing } from "../../../../../../shared/tiles.js";
import { ObstacleLedger } from "../../../../../../server/cleaner/planner/ObstacleLedger.js";
import { defaultStrategy, laneAxis } from "../../../../../../server/cleaner/planner/strategies/default.js";
import { TileMap } from "../../../../../../server/cleaner/planner/TileMap.js";
import { replay } from "../bruteForce.js";
import { goalsInOrder, inputFor } from "./drive.js";

const strategy = defaultStrategy();

const room = (cols: number, rows: number, col = 0, row = 0, facing: Facing = "s"): RoomInfo => ({
  name: "r",
  cols,
  rows,
  start: { col, row },
  end: { col: cols - 1, row: rows - 1 },
  robot: { col, row, facing },
});

describe("laneAxis", () => {
  // [room, axis, sweep]: the lanes that sweep the empty room the cheapest and end nearest the end-point
  const table: Array<[string, RoomInfo, "col" | "row", 1 | -1]> = [
    ["8×8 facing s: columns, no turn first (a tie with rows goes to columns)", room(8, 8), "col", 1],
    ["8×8 facing e: rows", room(8, 8, 0, 0, "e"), "row", 1],
    ["15×8: 15 columns end at the bottom right", room(15, 8), "col", 1],
    ["10×7 facing s: 7 rows end at the bottom right, 10 columns at the top", room(10, 7), "row", 1],
    ["6×15: 6 long columns beat 15 short rows", room(6, 15), "col", 1],
    ["from the right edge the sweep goes right to left", room(7, 7, 6, 0), "col", -1],
  ];
  it.each(table)("%s", (_name, r, axis, sweep) => {
    expect(laneAxis(r)).toEqual({ axis, sweep });
  });
});

describe("default strategy", () => {
  it("keeps going straight along a lane while the tile ahead is 0, with no search", () => {
    // 3×2, lanes along the columns: facing s, (0,1) ahead
    const out = strategy.next(inputFor(TileMap.fromRows(["100", "000"]), { col: 0, row: 0, facing: "s" }));
    expect(out.decision).toEqual({
      kind: "goal",
      goal: { col: 0, row: 1 },
      path: { moves: ["w"], poses: [{ col: 0, row: 1, facing: "s" }], cost: 1 },
    });
  });

  it("does not run on across the lanes: at the end of a lane it turns into the next one", () => {
    // at (1,3) facing e after the step from lane 0 into lane 1: on up lane 1, not on into lane 2
    const map = TileMap.fromRows(["100", "100", "100", "110"]);
    const out = strategy.next(inputFor(map, { col: 1, row: 3, facing: "e" }));
    expect(out.decision).toMatchObject({
      kind: "goal",
      goal: { col: 1, row: 2 },
      path: { moves: ["a", "w"] },
    });
  });

  it("sweeps an empty room lane by lane, ending at the far side", () => {
    const map = TileMap.empty(3, 3).visit({ col: 0, row: 0 });
    const goals = goalsInOrder(strategy, inputFor(map, { col: 0, row: 0, facing: "s" }));
    expect(goals.map((g) => `${g.col},${g.row}`)).toEqual([
      "0,1",
      "0,2",
      "1,2",
      "1,1",
      "1,0",
      "2,0",
      "2,1",
      "2,2",
    ]);
  });

  it("picks the nearest 0 by path cost, turns included, in the first lane with one", () => {
    // a 1-row room: lanes along the row. (0,0) is one tile away but behind the robot (cost 3), (3,0) two
    // tiles ahead (cost 2)
    const out = strategy.next(inputFor(TileMap.fromRows(["0110"]), { col: 1, row: 0, facing: "e" }));
    expect(out.decision).toMatchObject({ kind: "goal", goal: { col: 3, row: 0 } });
  });

  const pockets: Array<[string, string[]]> = [
    ["walled in by x", ["11x0", "11xx", "1111"]],
    ["behind a suspected obstacle still backing off", ["11t0", "11xx", "1111"]],
  ];
  it.each(pockets)("never aims at a 0 %s", (_name, rows) => {
    const map = TileMap.fromRows(rows);
    const ledger = ObstacleLedger.empty(map.size, map.cols).record(2, false, 0);
    const out = strategy.next({
      ...inputFor(map, { col: 0, row: 2, facing: "n" }, 100),
      memory: { ledger, gaveUp: false },
    });
    expect(out.decision.kind).not.toBe("goal");
  });

  it("cleans 0s before re-checking a p that is not on its way", () => {
    const map = TileMap.fromRows(["11111", "11111", "p1110"]);
    const goals = goalsInOrder(strategy, inputFor(map, { col: 3, row: 0, facing: "s" }));
    expect(goals).toEqual([
      { col: 4, row: 2 },
      { col: 0, row: 2 },
    ]);
  });

  it("re-checks a due suspect straight ahead at once: one move, no trip back later", () => {
    const map = TileMap.fromRows(["1000", "p000", "0000"]);
    const out = strategy.next(inputFor(map, { col: 0, row: 0, facing: "s" }));
    expect(out.decision).toMatchObject({ kind: "goal", goal: { col: 0, row: 1 }, path: { moves: ["w"] } });
  });

  it("turns t into p once its back-off is over, and aims at it", () => {
    const map = TileMap.fromRows(["1t1"]);
    const ledger = ObstacleLedger.empty(3).record(1, false, 0);
    const memory = { ledger, gaveUp: false };
    const early = strategy.next({ ...inputFor(map, { col: 0, row: 0, facing: "s" }, 500), memory });
    expect(early.decision).toEqual({ kind: "wait", until: 1000 });
    const due = strategy.next({ ...inputFor(map, { col: 0, row: 0, facing: "s" }, 1000), memory });
    expect(due.map.toRows()).toEqual(["1p1"]);
    expect(due.decision).toMatchObject({ kind: "goal", goal: { col: 1, row: 0 } });
  });

  it("waits in place for a tile it faces rather than driving away to re-check another", () => {
    // the p at (4,0) could be re-checked now, round by the lower row; the t ahead is due at 3000
    const map = TileMap.fromRows(["1t11p", "11111"]);
    const ledger = ObstacleLedger.empty(10, 5).record(1, true, 0).record(1, true, 1000).record(4, false, 0);
    const out = strategy.next({
      ...inputFor(map, { col: 0, row: 0, facing: "e" }, 1500),
      memory: { ledger, gaveUp: false },
    });
    // bumped twice, once a failed recheck, the last time at 1000: due at 1000 + 1000 × 2
    expect(out.decision).toEqual({ kind: "wait", until: 3000 });
  });

  it("waits in place for the recheck of an object it has just met, even with floor left to clean", () => {
    const map = TileMap.fromRows(["1t00", "0000"]);
    const ledger = ObstacleLedger.empty(8, 4).record(1, false, 500, "chair", { aligned: true, facing: 1 });
    const out = strategy.next({
      ...inputFor(map, { col: 0, row: 0, facing: "e" }, 600),
      memory: { ledger, gaveUp: false },
    });
    // on the grid: two rechecks over 20 s, the first at 20 s × (1/2)^1.5
    expect(out.decision).toEqual({ kind: "wait", until: 500 + 20_000 * 0.5 ** 1.5 });
    // a moving object's tile is not waited for: the robot cleans on
    const moving = ledger.withObject(0, { moving: true });
    const on = strategy.next({
      ...inputFor(map, { col: 0, row: 0, facing: "e" }, 600),
      memory: { ledger: moving, gaveUp: false },
    });
    expect(on.decision.kind).toBe("goal");
  });

  it("avoids the obstacles of a loaded map from the first move", () => {
    const map = TileMap.fromSaved(["0x00", "0x00", "0000"]).visit({ col: 0, row: 0 });
    const from = { col: 0, row: 0, facing: "s" as const };
    const goals = goalsInOrder(strategy, inputFor(map, from));
    expect(goals).toHaveLength(9);
    expect(goals).not.toContainEqual({ col: 1, row: 0 });
    expect(goals).not.toContainEqual({ col: 1, row: 1 });
  });

  it("is done when nothing reachable is left, ignoring an enclosed pocket", () => {
    const out = strategy.next(
      inputFor(TileMap.fromRows(["11x0", "1xx0", "11x0"]), { col: 0, row: 0, facing: "s" }),
    );
    expect(out.decision).toEqual({ kind: "done" });
  });

  it("cleans a 200×200 room with furniture", () => {
    const rows = Array.from({ length: 200 }, (_, r) =>
      Array.from({ length: 200 }, (_, c) => (r % 9 === 4 && c % 17 !== 8 ? "x" : "0")).join(""),
    );
    let map = TileMap.fromRows(rows).visit({ col: 0, row: 0 });
    let input = inputFor(map, { col: 0, row: 0, facing: "s" });
    // a few decisions from the start, one far into the room
    for (const pose of [input.pose, { col: 150, row: 120, facing: "w" as const }]) {
      input = { ...input, pose, map };
      const out = strategy.next(input);
      expect(out.decision.kind).toBe("goal");
      if (out.decision.kind === "goal") expect(replay(out.map, pose, out.decision.path)).toBeGreaterThan(0);
      map = out.map.visit(pose);
    }
    const cleaned = TileMap.fromRows(rows.map((r) => r.replace(/0/g, "1")));
    expect(strategy.next({ ...input, map: cleaned.recheckAll() }).decision).toEqual({ kind: "done" });
  });
});

import { describe, expect, it } from "vitest";
import { ObstacleLedger } from "../../../../../../server/cleaner/planner/ObstacleLedger.js";
import { defaultStrategy } from "../../../../../../server/cleaner/planner/strategies/default.js";
import { TileMap } from "../../../../../../server/cleaner/planner/TileMap.js";
import { replay } from "../bruteForce.js";
import { goalsInOrder, inputFor } from "./drive.js";

const strategy = defaultStrategy();

describe("default strategy", () => {
  it("keeps going straight while the tile ahead is 0", () => {
    const out = strategy.next(inputFor(TileMap.fromRows(["100", "000"]), { col: 0, row: 0, facing: "e" }));
    expect(out.decision).toMatchObject({ kind: "goal", goal: { col: 1, row: 0 }, path: { moves: ["w"] } });
  });

  it("picks the nearest 0 by path cost, turns included", () => {
    // (0,0) is one tile away but behind the robot (cost 3); (3,0) is two tiles ahead (cost 2)
    const out = strategy.next(inputFor(TileMap.fromRows(["0110"]), { col: 1, row: 0, facing: "e" }));
    expect(out.decision).toMatchObject({ kind: "goal", goal: { col: 3, row: 0 } });
  });

  const pockets: Array<[string, string[]]> = [
    ["walled in by x", ["11x0", "11xx", "1111"]],
    ["behind a suspected obstacle still backing off", ["11t0", "11xx", "1111"]],
  ];
  it.each(pockets)("never aims at a 0 %s", (_name, rows) => {
    const map = TileMap.fromRows(rows);
    const ledger = ObstacleLedger.empty(map.size).record(2, false, 0);
    const out = strategy.next({
      ...inputFor(map, { col: 0, row: 2, facing: "n" }, 100),
      memory: { ledger, gaveUp: false },
    });
    expect(out.decision.kind === "goal" && out.decision.goal).not.toEqual({ col: 3, row: 0 });
    expect(out.decision.kind).not.toBe("goal");
  });

  it("cleans 0s first, then re-checks p tiles", () => {
    const map = TileMap.fromRows(["1p11", "1110"]);
    const goals = goalsInOrder(strategy, inputFor(map, { col: 0, row: 0, facing: "e" }));
    expect(goals).toEqual([
      { col: 3, row: 1 },
      { col: 1, row: 0 },
    ]);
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
    const ledger = ObstacleLedger.empty(10).record(1, true, 0).record(1, true, 1000).record(4, false, 0);
    const out = strategy.next({
      ...inputFor(map, { col: 0, row: 0, facing: "e" }, 1500),
      memory: { ledger, gaveUp: false },
    });
    // bumped twice, the last time at 1000: due at 1000 + 1000 × 2
    expect(out.decision).toEqual({ kind: "wait", until: 3000 });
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

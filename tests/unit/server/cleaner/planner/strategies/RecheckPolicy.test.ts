import { describe, expect, it } from "vitest";
import { ObstacleLedger } from "../../../../../../server/cleaner/planner/ObstacleLedger.js";
import { RecheckPolicy } from "../../../../../../server/cleaner/planner/strategies/RecheckPolicy.js";
import { TileMap } from "../../../../../../server/cleaner/planner/TileMap.js";

const cell = { col: 1, row: 0 };

/** Bump the tile at `cell` `times` times, rechecking it in between, as a cat that never leaves would. */
function bumpRepeatedly(policy: RecheckPolicy, times: number): string[] {
  let map = TileMap.fromRows(["101"]);
  let ledger = ObstacleLedger.empty(map.size);
  const states: string[] = [];
  for (let k = 0; k < times; k++) {
    ({ map, ledger } = policy.bump(map, ledger, cell, k * 100_000));
    states.push(map.get(cell));
    map = map.recheck(cell);
  }
  return states;
}

describe("RecheckPolicy", () => {
  const table: Array<[number, string[]]> = [
    [1, ["t", "x"]], // 2018: a p that fails is an obstacle for good
    [2, ["t", "t", "x"]],
    [3, ["t", "t", "t", "x"]],
  ];
  it.each(table)("maxRechecks %i: the tile goes %j", (max, states) => {
    expect(bumpRepeatedly(new RecheckPolicy(max, 0), states.length)).toEqual(states);
  });

  it("turns a cleaned tile a mobile obstacle stands on into t", () => {
    const policy = new RecheckPolicy(3, 0);
    const map = TileMap.fromRows(["111"]);
    const out = policy.bump(map, ObstacleLedger.empty(3), cell, 0);
    expect(out.map.toRows()).toEqual(["1t1"]);
    expect(out.ledger.bumps(1)).toBe(1);
    expect(out.ledger.failedRechecks(1)).toBe(0);
  });

  it("backs off twice as long after each bump", () => {
    const policy = new RecheckPolicy(3, 1000);
    let ledger = ObstacleLedger.empty(3);
    expect(policy.dueAt(ledger, 1)).toBe(-Infinity);
    ledger = ledger.record(1, false, 5000);
    expect(policy.dueAt(ledger, 1)).toBe(6000);
    ledger = ledger.record(1, true, 10_000);
    expect(policy.dueAt(ledger, 1)).toBe(12_000);
    ledger = ledger.record(1, true, 20_000);
    expect(policy.dueAt(ledger, 1)).toBe(24_000);
  });

  it("rechecks only the t tiles whose back-off is over and says when the next one is due", () => {
    const policy = new RecheckPolicy(3, 1000);
    const map = TileMap.fromRows(["t0t", "0t0"]);
    const ledger = ObstacleLedger.empty(6).record(0, false, 0).record(2, false, 500).record(4, false, 2000);
    const out = policy.recheckDue(map, ledger, 1200);
    expect(out.map.toRows()).toEqual(["p0t", "0t0"]);
    expect(out.rechecked).toBe(1);
    expect(out.nextDue).toBe(1500);
    const later = policy.recheckDue(map, ledger, 5000);
    expect([later.map.toRows(), later.rechecked, later.nextDue]).toEqual([["p0p", "0p0"], 3, null]);
  });

  it("refuses nonsense settings", () => {
    expect(() => new RecheckPolicy(0, 0)).toThrow(RangeError);
    expect(() => new RecheckPolicy(1.5, 0)).toThrow(RangeError);
    expect(() => new RecheckPolicy(3, -1)).toThrow(RangeError);
  });
});

describe("ObstacleLedger", () => {
  it("records bumps without changing the ledger it came from", () => {
    const empty = ObstacleLedger.empty(4);
    const once = empty.record(2, false, 7);
    const twice = once.record(2, true, 9);
    expect([empty.bumps(2), once.bumps(2), twice.bumps(2)]).toEqual([0, 1, 2]);
    expect([once.failedRechecks(2), twice.failedRechecks(2)]).toEqual([0, 1]);
    expect([empty.lastBumpAt(2), once.lastBumpAt(2), twice.lastBumpAt(2)]).toEqual([-Infinity, 7, 9]);
    expect(() => empty.record(4, false, 0)).toThrow(RangeError);
  });
});

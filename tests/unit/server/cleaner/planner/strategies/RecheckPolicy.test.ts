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

describe("RecheckPolicy, learning per object (default strategy)", () => {
  const F = 20_000;
  const policy = new RecheckPolicy(3, 1000, { fixedAfterMs: F });
  const grid = { object: "table", elapsedMs: 0, facing: "s" } as const;
  /** bump `cell` of a fresh ledger's map at `now` with `hit` */
  const bumpAll = (rows: string[], hits: Array<[number, number, number, object]>) => {
    let map = TileMap.fromRows(rows);
    let ledger = ObstacleLedger.empty(map.size, map.cols);
    for (const [col, row, now, hit] of hits) {
      ({ map, ledger } = policy.bump(map, ledger, { col, row }, now, hit));
    }
    return { map, ledger };
  };

  it("makes furniture met on the tile grid at two places x at once: two tiles, no recheck", () => {
    const { map, ledger } = bumpAll(
      ["0000", "0000"],
      [
        [0, 1, 0, grid],
        [1, 1, 100, grid],
      ],
    );
    expect(map.toRows()).toEqual(["0000", "xx00"]);
    expect(ledger.objects[0]).toMatchObject({ name: "table", fixed: true, moving: false });
    // a later bump at a new tile of the fixed table: x at once
    expect(policy.bump(map, ledger, { col: 2, row: 1 }, 200, grid).map.get({ col: 2, row: 1 })).toBe("x");
    // one tile met from two sides is two places on the grid too
    const sides = bumpAll(["000"], [[1, 0, 0, grid]]);
    const other = policy.bump(sides.map, sides.ledger, { col: 1, row: 0 }, 50, { ...grid, facing: "w" });
    expect(other.map.toRows()).toEqual(["0x0"]);
  });

  it("re-checks furniture met on the grid at one place once, fixedAfterMs after, then makes it x", () => {
    let { map, ledger } = bumpAll(["000"], [[1, 0, 0, grid]]);
    expect(map.toRows()).toEqual(["0t0"]);
    expect(policy.dueAt(ledger, 1)).toBe(F);
    // a recheck before its time (met on the way) does not fix it: it may be a bag about to be taken away
    map = map.recheck({ col: 1, row: 0 });
    ({ map, ledger } = policy.bump(map, ledger, { col: 1, row: 0 }, 5000, grid));
    expect(map.toRows()).toEqual(["0t0"]);
    map = map.recheck({ col: 1, row: 0 });
    ({ map, ledger } = policy.bump(map, ledger, { col: 1, row: 0 }, F, grid));
    expect(map.toRows()).toEqual(["0x0"]);
    expect(ledger.objects[0]).toMatchObject({ name: "table", fixed: true });
  });

  it("does not count bumps off the grid as met on the grid, nor one that was off it once", () => {
    const off = { ...grid, elapsedMs: 120 };
    const { map } = bumpAll(
      ["0000"],
      [
        [1, 0, 0, grid],
        [1, 0, 10, off],
        [2, 0, 20, grid],
      ],
    );
    expect(map.toRows()).toEqual(["0tt0"]);
  });

  it("re-checks an object off the grid maxRechecks times over fixedAfterMs, then makes all its tiles x at once", () => {
    const off = { object: "table", elapsedMs: 120, facing: "s" } as const;
    let { map, ledger } = bumpAll(
      ["0000", "0000"],
      [
        [0, 1, 0, off],
        [1, 1, 100, off],
      ],
    );
    expect(map.toRows()).toEqual(["0000", "tt00"]);
    for (const k of [1, 2, 3]) {
      const due = policy.dueAt(ledger, 4);
      expect(due).toBeCloseTo(F * (k / 3) ** 1.5, 6);
      map = map.recheck({ col: 0, row: 1 });
      ({ map, ledger } = policy.bump(map, ledger, { col: 0, row: 1 }, due, off));
    }
    // one recheck round for the table, not one per tile: (1,1) is x without being re-checked
    expect(map.toRows()).toEqual(["0000", "xx00"]);
    expect(ledger.objects[0]).toMatchObject({ name: "table", fixed: true, moving: false });
  });

  it("needs maxRechecks rechecks for an object off the grid (it may be a ball that keeps coming back)", () => {
    const offGrid = { object: "plant", elapsedMs: 150, facing: "s" } as const;
    let { map, ledger } = bumpAll(["000"], [[1, 0, 0, offGrid]]);
    const due: number[] = [];
    for (let k = 0; k < 3; k++) {
      due.push(policy.dueAt(ledger, 1));
      map = map.recheck({ col: 1, row: 0 });
      ({ map, ledger } = policy.bump(map, ledger, { col: 1, row: 0 }, due[k]!, offGrid));
    }
    expect(due.map((d) => Math.round(d))).toEqual([
      Math.round(F * (1 / 3) ** 1.5),
      Math.round(F * (2 / 3) ** 1.5),
      F,
    ]);
    expect(map.toRows()).toEqual(["0x0"]);
  });

  it("fills the box between the tiles where one object was bumped: suspects with no bump, x with it", () => {
    const off = { ...grid, elapsedMs: 120 };
    let { map, ledger } = bumpAll(
      ["00000", "00000"],
      [
        [1, 0, 0, off],
        [3, 0, 10, off],
      ],
    );
    expect(map.toRows()).toEqual(["0ttt0", "00000"]);
    expect(ledger.inferred(2)).toBe(true);
    expect(ledger.inferred(1)).toBe(false);
    // found fixed on a bumped tile: the inferred one goes with it
    for (const k of [1, 2, 3]) {
      map = map.recheck({ col: 1, row: 0 });
      ({ map, ledger } = policy.bump(map, ledger, { col: 1, row: 0 }, F * (k / 3) ** 1.5, off));
    }
    expect(map.toRows()).toEqual(["0xxx0", "00000"]);
    // on the grid at both ends: x at once, the tile between too
    expect(
      bumpAll(
        ["00000"],
        [
          [1, 0, 0, grid],
          [3, 0, 10, grid],
        ],
      ).map.toRows(),
    ).toEqual(["0xxx0"]);
    // without filling boxes the tile between stays unknown
    const plain = new RecheckPolicy(3, 1000, { fixedAfterMs: F, fillBoxes: false });
    let m = TileMap.fromRows(["00000"]);
    let l = ObstacleLedger.empty(5);
    ({ map: m, ledger: l } = plain.bump(m, l, { col: 1, row: 0 }, 0, off));
    ({ map: m } = plain.bump(m, l, { col: 3, row: 0 }, 10, off));
    expect(m.toRows()).toEqual(["0t0t0"]);
  });

  it("learns that an object moves when the robot stands inside its box: inferred tiles unknown again, x back to t", () => {
    let { map, ledger } = bumpAll(
      ["00000"],
      [
        [1, 0, 0, grid],
        [3, 0, 10, grid],
      ],
    );
    // found fixed, then the robot is on (3,0): nothing fixed was there
    map = map.recheck({ col: 1, row: 0 });
    ({ map, ledger } = policy.bump(map, ledger, { col: 1, row: 0 }, 8000, grid));
    map = map.recheck({ col: 1, row: 0 });
    ({ map, ledger } = policy.bump(map, ledger, { col: 1, row: 0 }, F, grid));
    expect(map.toRows()).toEqual(["0xxx0"]);
    ({ map, ledger } = policy.observe(
      map.unconfirm({ col: 3, row: 0 }).recheck({ col: 3, row: 0 }).visit({ col: 3, row: 0 }),
      ledger,
      { col: 3, row: 0 },
    ));
    expect(map.toRows()).toEqual(["0t010"]);
    expect(ledger.objects[0]).toMatchObject({ moving: true, fixed: false });
    expect(ledger.bumps(2)).toBe(0);
  });

  it("learns that an object moves when one box cannot span the tiles where it was bumped", () => {
    // (1,0) was cleaned: an object bumped at (0,0) and at (2,0) is not one fixed box
    const { map, ledger } = bumpAll(
      ["010"],
      [
        [0, 0, 0, { object: "ball", elapsedMs: 100, facing: "e" }],
        [2, 0, 500, { object: "ball", elapsedMs: 100, facing: "w" }],
      ],
    );
    expect(ledger.objects[0]).toMatchObject({ name: "ball", moving: true });
    expect(map.toRows()).toEqual(["t1t"]);
  });

  it("learns that an object moves when its edge is met elsewhere from the same heading", () => {
    const cat = (elapsedMs: number) => ({ object: "cat", elapsedMs, facing: "s" }) as const;
    let { map, ledger } = bumpAll(["0"], [[0, 0, 0, cat(100)]]);
    map = map.recheck({ col: 0, row: 0 });
    ({ map, ledger } = policy.bump(map, ledger, { col: 0, row: 0 }, 5000, cat(105)));
    expect(ledger.objects[0]?.moving).toBe(false);
    map = map.recheck({ col: 0, row: 0 });
    ({ ledger } = policy.bump(map, ledger, { col: 0, row: 0 }, 9000, cat(300)));
    expect(ledger.objects[0]?.moving).toBe(true);
  });

  it("re-checks a moving object's tile with back-off (doubled up to 8 s), gives it up after 2 × maxRechecks, never x", () => {
    let map = TileMap.fromRows(["0"]);
    let ledger = ObstacleLedger.empty(1).sawMove("ball");
    const ball = { object: "ball", elapsedMs: 100, facing: "s" } as const;
    const states: string[] = [];
    const due: number[] = [];
    for (let k = 0; k < 7; k++) {
      const now = k === 0 ? 0 : policy.dueAt(ledger, 0);
      due.push(now);
      if (k > 0) map = map.recheck({ col: 0, row: 0 });
      ({ map, ledger } = policy.bump(map, ledger, { col: 0, row: 0 }, now, ball));
      states.push(map.get({ col: 0, row: 0 }));
    }
    expect(states).toEqual(["t", "t", "t", "t", "t", "t", "t"]);
    expect(due).toEqual([0, 1000, 3000, 7000, 15_000, 23_000, 31_000]);
    expect(policy.dueAt(ledger, 0)).toBe(Infinity);
    // given up: no wait for it
    expect(policy.recheckDue(map, ledger, 1e9)).toEqual({ map, rechecked: 0, nextDue: null });
  });

  it("learns that an object moves when it touches the robot where nothing fixed can, and rechecks its x tiles", () => {
    let { map, ledger } = bumpAll(["000"], [[1, 0, 0, grid]]);
    map = map.recheck({ col: 1, row: 0 });
    ({ map, ledger } = policy.bump(map, ledger, { col: 1, row: 0 }, 8000, grid));
    map = map.recheck({ col: 1, row: 0 });
    ({ map, ledger } = policy.bump(map, ledger, { col: 1, row: 0 }, F, grid));
    expect(map.toRows()).toEqual(["0x0"]);
    ({ map, ledger } = policy.sawMove(map, ledger, "table"));
    expect(map.toRows()).toEqual(["0t0"]);
    expect(policy.sawMove(map, ledger, "dog").ledger.objects.map((o) => [o.name, o.moving])).toEqual([
      ["table", true],
      ["dog", true],
    ]);
  });

  it("learns nothing per object without fixedAfterMs (2018), nor from a collision that names nothing", () => {
    const plain = new RecheckPolicy(1, 0);
    const out = plain.bump(TileMap.fromRows(["00"]), ObstacleLedger.empty(2), { col: 1, row: 0 }, 0, grid);
    expect(out.ledger.objects).toEqual([]);
    expect(plain.sawMove(out.map, out.ledger, "cat").ledger.objects).toEqual([]);
    const anon = policy.bump(TileMap.fromRows(["00"]), ObstacleLedger.empty(2), { col: 1, row: 0 }, 0, {});
    expect(anon.ledger.objects).toEqual([]);
    expect(anon.map.toRows()).toEqual(["0t"]);
  });
});

describe("ObstacleLedger, objects", () => {
  it("puts each tile down to the object last bumped there, with the box around its tiles", () => {
    const a = ObstacleLedger.empty(12, 4).record(5, false, 1, "sofa").record(7, false, 2, "sofa");
    expect(a.objects).toEqual([
      { name: "sofa", moving: false, fixed: false, box: { minCol: 1, maxCol: 3, minRow: 1, maxRow: 1 } },
    ]);
    expect(a.tilesOf(0)).toEqual([5, 7]);
    // another object at tile 5: its story starts again
    const b = a.record(5, true, 9, "cat");
    expect([b.objectAtTile(5)?.name, b.firstBumpAt(5), b.failedRechecks(5)]).toEqual(["cat", 9, 0]);
    expect(a.objectAtTile(5)?.name).toBe("sofa");
    expect(b.forget(7).tilesOf(0)).toEqual([]);
    expect(b.forget(7).bumps(7)).toBe(0);
    expect(() => ObstacleLedger.empty(10, 4)).toThrow(RangeError);
  });

  it("remembers whether every bump of a tile was on the tile border, and the last bump's heading and time", () => {
    const l = ObstacleLedger.empty(2).record(0, false, 0, "t", { aligned: true, elapsedMs: 0, facing: 2 });
    expect([l.aligned(0), l.lastHit(0)]).toEqual([true, { elapsedMs: 0, facing: 2 }]);
    const l2 = l.record(0, true, 5, "t", { aligned: false, elapsedMs: 40, facing: 1 });
    expect([l2.aligned(0), l2.lastHit(0)]).toEqual([false, { elapsedMs: 40, facing: 1 }]);
    expect(ObstacleLedger.empty(2).lastHit(1).facing).toBe(-1);
  });
});

import { describe, expect, it } from "vitest";
import { TileMap } from "../../../../../server/cleaner/planner/TileMap.js";
import type { Session } from "../../../../../server/cleaner/session/Session.js";
import { step } from "../../../../../server/cleaner/session/step.js";
import { cleaning, ev, feed, movesOf } from "./fixtures.js";

/** START at 100: the robot at (0,0) facing s sends move 0, w into (0,1). */
/** A tick at `t`, with fresh thermometer and clock readings (a long wait must not look like a silent sensor). */
const tickAt = (s: Session, t: number) =>
  feed(s, [ev.temperature(20, t), ev.clock("10:00:00", t), ev.tick(t)]);
const bumped = (elapsedMs?: number): Session => step(cleaning(), ev.hit(0, 300, elapsedMs)).session;

describe("collisions", () => {
  it("mark the tile ahead, count the bump, log it, and stay part-way in: no backing up yet (default)", () => {
    const out = step(cleaning(), ev.hit(0, 300, 200));
    expect(out.session.map.get({ col: 0, row: 1 })).toBe("t");
    expect(out.session.bumps).toBe(1);
    expect(out.effects[0]).toEqual({
      type: "log",
      level: "info",
      message: "bumped into table at (0,1)",
      data: { object: "table", col: 0, row: 1, tile: "t" },
    });
    // an object just met: the robot waits where it stopped for its recheck
    expect(movesOf(out.effects)).toEqual([]);
    expect(out.session.partway).toBe(200);
    expect(out.session.backing).toBeNull();
    expect(out.session.pose).toEqual({ col: 0, row: 0, facing: "s" });
  });

  it("seed: back up at once for the time the move ran, 2018's realigning", () => {
    const out = step(cleaning({ strategy: "seed" }), ev.hit(0, 300, 200));
    expect(movesOf(out.effects)).toEqual([{ move: "s", ms: 200, seq: 1 }]);
    expect(out.session.backing).toEqual({ move: "s", remainingMs: 200, failures: 0, retryAt: null });
    expect(out.session.partway).toBe(0);
  });

  it("seed: back up even when the bump stopped the robot on its tile, for 0 ms (2018 always did)", () => {
    const out = step(cleaning({ strategy: "seed" }), ev.hit(0, 300, 0));
    expect(movesOf(out.effects)).toEqual([{ move: "s", ms: 0, seq: 1 }]);
    const back = step(out.session, ev.done(1, 300));
    expect(back.session.backing).toBeNull();
    expect(back.session.pose).toEqual({ col: 0, row: 0, facing: "s" });
    // planned again from the tile: round the suspect, not into it
    expect(movesOf(back.effects)[0]?.move).not.toBe("w");
  });

  it("take the time since the move was sent as how far it went when the robot does not say", () => {
    expect(step(cleaning(), ev.hit(0, 420)).session.partway).toBe(320);
    expect(movesOf(step(cleaning({ strategy: "seed" }), ev.hit(0, 420)).effects)).toEqual([
      { move: "s", ms: 320, seq: 1 },
    ]);
  });

  it("skip backing up when the move did not get going", () => {
    const out = step(cleaning(), ev.hit(0, 300, 0));
    expect(movesOf(out.effects)).toEqual([]);
    expect(out.session.backing).toBeNull();
    expect(out.session.partway).toBe(0);
    expect(out.session.inFlight).toBeNull();
  });

  it("wait where the robot stands for the recheck of an object just met, then try it again", () => {
    // a table on the tile grid (the bump came before the robot moved): rechecked once, 20 s after
    const first = step(cleaning(), ev.hit(0, 300, 0));
    expect(first.session.waitUntil).toBe(20_300);
    expect(tickAt(first.session, 20_250).all.filter((e) => e.type !== "timer")).toEqual([]);
    const retry = tickAt(first.session, 20_500);
    expect(movesOf(retry.all)).toEqual([{ move: "w", ms: 500, seq: 1 }]);
    expect(retry.session.map.get({ col: 0, row: 1 })).toBe("p");
    // still there, on the tile border: x, fixed, planned round
    const again = step(retry.session, ev.hit(1, 20_510, 0));
    expect(again.session.map.get({ col: 0, row: 1 })).toBe("x");
    expect(again.session.memory.ledger.objects).toEqual([
      { name: "table", moving: false, fixed: true, box: { minCol: 0, maxCol: 0, minRow: 1, maxRow: 1 } },
    ]);
    expect(movesOf(again.effects)).toHaveLength(1);
  });

  it("resume the move for the rest of its time once what stopped it has gone (a ball rolled away)", () => {
    const stopped = bumped(200);
    // the object was just met: wait for its recheck (off the grid: three over 20 s, the first at 3.85 s)
    const due = 300 + 20_000 * (1 / 3) ** 1.5;
    expect(stopped.waitUntil).toBeCloseTo(due, 6);
    const retry = tickAt(stopped, Math.ceil(due));
    expect(movesOf(retry.all)).toEqual([{ move: "w", ms: 300, seq: 1 }]);
    // the tile is free now: the object moved, the tile is clean, the robot on it and aligned
    const through = step(retry.session, ev.done(1, Math.ceil(due) + 300));
    expect(through.session.map.get({ col: 0, row: 1 })).toBe("1");
    expect(through.session.pose).toMatchObject({ col: 0, row: 1 });
    expect(through.session.partway).toBe(0);
    expect(through.session.memory.ledger.objects[0]).toMatchObject({ name: "table", moving: true });
  });

  it("back up before any other move from part-way into a tile, then plan again from the tile", () => {
    // 200 ms into (0,1), which is now known blocked: the next move is no resume, so first back onto (0,0)
    const stopped = bumped(200);
    const blocked: Session = { ...stopped, map: stopped.map.confirm({ col: 0, row: 1 }), waitUntil: 400 };
    const realign = tickAt(blocked, 500);
    expect(movesOf(realign.all)).toEqual([{ move: "s", ms: 200, seq: 1 }]);
    expect(realign.session.backing).toEqual({ move: "s", remainingMs: 200, failures: 0, retryAt: null });
    expect(realign.session.partway).toBe(0);
    const back = step(realign.session, ev.done(1, 700));
    expect(back.session.backing).toBeNull();
    expect(back.session.pose).toEqual({ col: 0, row: 0, facing: "s" });
    expect(movesOf(back.effects)).toHaveLength(1);
    expect(movesOf(back.effects)[0]?.move).toMatch(/^[ad]$/);
    // something in the way backing up came after the robot, where it had just been: it moves
    const cat = step(realign.session, ev.hit(1, 600, 50, "cat"));
    expect(cat.session.memory.ledger.objects.find((o) => o.name === "cat")?.moving).toBe(true);
    expect(cat.session.backing).toMatchObject({ move: "s", remainingMs: 150, failures: 1 });
  });

  it("from part-way into a tile, a plan that starts backward is one move: back onto its tile and on", () => {
    // (0,1) facing s, 200 ms into (0,2), which is known blocked: backward onto (0,0) spares backing up first
    const at01 = step(cleaning(), ev.done(0, 600)).session;
    const stopped = step(at01, ev.hit(1, 900, 200)).session;
    const blocked: Session = { ...stopped, map: stopped.map.confirm({ col: 0, row: 2 }), waitUntil: 1000 };
    const back = tickAt(blocked, 1000);
    expect(movesOf(back.all)).toEqual([{ move: "s", ms: 700, seq: 2 }]);
    expect(back.session.backing).toBeNull();
    expect(back.session.partway).toBe(200);
    const there = step(back.session, ev.done(2, 1700));
    expect(there.session.pose).toEqual({ col: 0, row: 0, facing: "s" });
    expect(there.session.partway).toBe(0);
    // a cat behind, met 300 ms past the robot's own tile: it is marked, and the robot moves back that far
    const cat = step(back.session, ev.hit(2, 1500, 500, "cat"));
    expect(cat.session.map.get({ col: 0, row: 0 })).toBe("t");
    expect(movesOf(cat.effects)).toEqual([{ move: "w", ms: 300, seq: 3 }]);
    expect(cat.session.backing).toMatchObject({ move: "w", remainingMs: 300 });
    // met before the robot was back on its tile: it still stands 50 ms into (0,2), so with the way back
    // taken it backs up those 50 ms before it turns
    const early = step(back.session, ev.hit(2, 1150, 150, "cat"));
    expect(movesOf(early.effects)).toEqual([{ move: "s", ms: 50, seq: 3 }]);
    expect(early.session.backing).toMatchObject({ move: "s", remainingMs: 50 });
    expect(early.session.memory.ledger.aligned(0)).toBe(false);
  });

  it("while backing up: wait longer after each blocked try (at most 4 s); lost after 16 tries", () => {
    let s = step(cleaning({ strategy: "seed" }), ev.hit(0, 300, 200)).session;
    const first = step(s, ev.hit(1, 380, 80, "cat"));
    expect(first.effects).toEqual([
      { type: "log", level: "warn", message: "bumped into cat while backing up" },
      { type: "timer", at: 630 }, // the retry, exactly when it is due
    ]);
    expect(first.session.backing).toEqual({ move: "s", remainingMs: 120, failures: 1, retryAt: 630 });
    // a tick before it (a timer a little early) changes nothing but asks for the timer again
    expect(step(first.session, ev.tick(500)).effects).toEqual([{ type: "timer", at: 630 }]);
    const retry = step(first.session, ev.tick(750));
    expect(movesOf(retry.effects)).toEqual([{ move: "s", ms: 120, seq: 2 }]);
    s = retry.session;
    let t = 1000;
    for (let k = 2; k <= 15; k++) {
      s = step(s, ev.hit(s.inFlight!.seq, t, 5, "cat")).session;
      expect(s.backing?.failures).toBe(k);
      expect(s.backing?.retryAt).toBe(t + Math.min(4000, 250 * 2 ** (k - 1)));
      t = s.backing!.retryAt!;
      s = tickAt(s, t).session;
      expect([s.phase, s.message, s.inFlight?.move]).toEqual(["cleaning", null, "s"]);
      t += 10;
    }
    const lost = step(s, ev.hit(s.inFlight!.seq, t, 5, "cat"));
    expect([lost.session.phase, lost.session.reason, lost.session.message]).toEqual([
      "stopped",
      "robot-lost",
      "the robot cannot move back onto its tile: cat blocked it 16 times",
    ]);
  });

  it("mark nothing outside the room on the floor's border", () => {
    const s = cleaning();
    const facingOut: Session = { ...s, pose: { col: 0, row: 0, facing: "n" } };
    const out = step(facingOut, ev.hit(0, 300, 0, "floor-border"));
    expect(out.session.map).toBe(s.map);
    expect(out.session.bumps).toBe(1);
    expect(out.effects[0]).toMatchObject({
      level: "warn",
      message: "bumped into floor-border at the edge of the room, beyond (0,0)",
    });
  });

  it("during a turn are logged, tell that the object moves, and the turn still counts when it ends", () => {
    const s = cleaning();
    const turning: Session = { ...s, inFlight: { seq: 0, move: "d", ms: 300, sentAt: 100 } };
    const touched = step(turning, ev.hit(0, 200, 0, "cat"));
    expect(touched.effects).toEqual([
      { type: "log", level: "warn", message: "cat touched the robot while it was turning" },
    ]);
    expect(touched.session.map).toBe(turning.map);
    expect(touched.session.inFlight).toBe(turning.inFlight);
    expect(touched.session.memory.ledger.objects).toEqual([
      { name: "cat", moving: true, fixed: false, box: null },
    ]);
    expect(step(touched.session, ev.done(0, 400)).session.pose.facing).toBe("w");
  });

  /** Bump the tile (0,1) at each time in `at`, re-checking it in between (its tile forced to p). */
  const bumpAt = (at: number[], elapsedMs: number, object = "table", settings = {}): string[] => {
    let s = cleaning(settings);
    const states: string[] = [];
    const tile = { col: 0, row: 1 };
    for (const t of at) {
      // the robot back on its tile before each try
      const inFlight = { seq: s.nextSeq, move: "w", ms: 500, sentAt: t - 1 } as const;
      s = { ...s, map: s.map.recheck(tile), partway: 0, backing: null, inFlight };
      s = feed(s, [ev.hit(s.nextSeq, t, elapsedMs, object)]).session;
      states.push(s.map.get(tile));
    }
    return states;
  };

  it.each([
    ["on the grid: x after one recheck, 20 s after it was met", [1000, 11_000, 21_000], 0, ["t", "t", "x"]],
    ["off the grid: x after three", [1000, 8000, 14_000, 21_000], 120, ["t", "t", "t", "x"]],
    [
      "never x before 20 s, however often it is tried",
      [1000, 2000, 3000, 4000, 5000],
      0,
      ["t", "t", "t", "t", "t"],
    ],
  ] as const)("re-check an object that stays: %s", (_name, at, elapsedMs, states) => {
    expect(bumpAt([...at], elapsedMs)).toEqual(states);
  });

  it("give a tile up after 6 failed rechecks of an object that moves (twice maxRechecks), never marking it x", () => {
    // from the same heading, the cat's edge is met at another place each time: it moves
    const s = cleaning();
    const tile = { col: 0, row: 1 };
    let cur = s;
    const states: string[] = [];
    [
      [1000, 100],
      [9000, 300],
      [12_000, 200],
      [20_000, 400],
      [30_000, 100],
      [50_000, 300],
      [90_000, 200],
    ].forEach(([t, elapsed]) => {
      cur = {
        ...cur,
        map: cur.map.recheck(tile),
        inFlight: { seq: cur.nextSeq, move: "w", ms: 500, sentAt: t! - 1 },
      };
      cur = feed(cur, [ev.hit(cur.nextSeq, t!, elapsed, "cat")]).session;
      states.push(cur.map.get(tile));
    });
    expect(states).toEqual(["t", "t", "t", "t", "t", "t", "t"]);
    expect(cur.memory.ledger.objects[0]).toMatchObject({ name: "cat", moving: true });
    expect(cur.memory.ledger.failedRechecks(cur.map.index(tile))).toBe(6);
    expect(cur.strategy.rechecks.dueAt(cur.memory.ledger, cur.map.index(tile))).toBe(Infinity);
  });

  it("re-check a tile on its own with no object learning (the seed, 2018): x after its one recheck", () => {
    expect(bumpAt([1000, 2000], 0, "table", { strategy: "seed" })).toEqual(["t", "x"]);
  });
});

describe("waiting for a recheck", () => {
  const tile = { col: 0, row: 2 };
  /**
   * The robot will face the t at (0,2), bumped at `bumpedAt` (its recheck due 1 s later); the p at (3,0)
   * waits: re-checking in place saves the trip. The first move ends at 600.
   */
  const waitingFrom = (bumpedAt: number) => {
    const s = cleaning();
    const map = TileMap.fromRows(["111p", "1111", "t111"]);
    const ledger = s.memory.ledger.record(map.index(tile), false, bumpedAt).record(3, false, 0);
    return step({ ...s, map, memory: { ...s.memory, ledger } }, ev.done(0, 600));
  };

  it("sends nothing until the back-off is over, then tries the tile again", () => {
    const waiting = waitingFrom(500);
    expect(waiting.effects).toEqual([{ type: "timer", at: 1500 }]); // no move: a timer for the wait's end
    expect(waiting.session.waitUntil).toBe(1500);
    const early = step(waiting.session, ev.tick(1250));
    expect(early).toEqual({ session: waiting.session, effects: [{ type: "timer", at: 1500 }] });
    const retry = step(waiting.session, ev.tick(1500));
    expect(movesOf(retry.effects)).toEqual([{ move: "w", ms: 500, seq: 1 }]);
    expect(retry.session.map.get(tile)).toBe("p");
    expect(retry.session.waitUntil).toBeNull();
  });

  it("a wait over at a fraction of a ms asks for the timer at the next whole ms (moves are whole ms)", () => {
    const waiting = waitingFrom(500.4);
    expect(waiting.session.waitUntil).toBe(1500.4);
    expect(waiting.effects).toEqual([{ type: "timer", at: 1501 }]);
    const retry = step(waiting.session, ev.tick(1501));
    expect(movesOf(retry.effects)).toEqual([{ move: "w", ms: 500, seq: 1 }]);
  });
});

import { describe, expect, it } from "vitest";
import { TileMap } from "../../../../../server/cleaner/planner/TileMap.js";
import type { Session } from "../../../../../server/cleaner/session/Session.js";
import { step } from "../../../../../server/cleaner/session/step.js";
import { cleaning, ev, feed, movesOf } from "./fixtures.js";

/** START at 100: the robot at (0,0) facing s sends move 0, w into (0,1). */
const bumped = (elapsedMs?: number): Session => step(cleaning(), ev.hit(0, 300, elapsedMs)).session;

describe("collisions", () => {
  it("mark the tile ahead, count the bump, log it and back up for the time the move ran", () => {
    const out = step(cleaning(), ev.hit(0, 300, 200));
    expect(out.session.map.get({ col: 0, row: 1 })).toBe("t");
    expect(out.session.bumps).toBe(1);
    expect(out.effects[0]).toEqual({
      type: "log",
      level: "info",
      message: "bumped into table at (0,1)",
      data: { object: "table", col: 0, row: 1, tile: "t" },
    });
    expect(movesOf(out.effects)).toEqual([{ move: "s", ms: 200, seq: 1 }]);
    expect(out.session.pose).toEqual({ col: 0, row: 0, facing: "s" });
  });

  it("back up for the time elapsed since the move was sent when the robot does not say", () => {
    expect(movesOf(step(cleaning(), ev.hit(0, 420)).effects)).toEqual([{ move: "s", ms: 320, seq: 1 }]);
  });

  it("skip backing up when the move did not get going, and plan on at once", () => {
    const out = step(cleaning(), ev.hit(0, 300, 0));
    const [move] = movesOf(out.effects);
    expect(move).toMatchObject({ seq: 1 });
    expect(move!.move).not.toBe("s");
    expect(out.session.backing).toBeNull();
  });

  it("plan on once the backing is done", () => {
    const out = step(bumped(200), ev.done(1, 600));
    expect(out.session.backing).toBeNull();
    expect(movesOf(out.effects)).toHaveLength(1);
    expect(movesOf(out.effects)[0]!.move).not.toBe("s");
  });

  it("while backing up: wait a tick, then back up the rest; lost after 5 tries", () => {
    let s = bumped(200);
    const first = step(s, ev.hit(1, 380, 80, "cat"));
    expect(first.effects).toEqual([
      { type: "log", level: "warn", message: "bumped into cat while backing up" },
    ]);
    expect(first.session.backing).toEqual({ remainingMs: 120, failures: 1, retry: true });
    const retry = step(first.session, ev.tick(500));
    expect(movesOf(retry.effects)).toEqual([{ move: "s", ms: 120, seq: 2 }]);
    s = retry.session;
    for (let k = 2; k <= 4; k++) {
      s = step(s, ev.hit(s.inFlight!.seq, 600 + k, 10, "cat")).session;
      expect(s.backing?.failures).toBe(k);
      s = step(s, ev.tick(700 + k)).session;
    }
    const lost = step(s, ev.hit(s.inFlight!.seq, 900, 10, "cat"));
    expect([lost.session.phase, lost.session.reason, lost.session.message]).toEqual([
      "stopped",
      "robot-lost",
      "the robot cannot back away: cat blocked it 5 times",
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

  it("during a turn are logged and the turn still counts when it ends", () => {
    const s = cleaning();
    const turning: Session = { ...s, inFlight: { seq: 0, move: "d", ms: 300, sentAt: 100 } };
    const touched = step(turning, ev.hit(0, 200, 0, "cat"));
    expect(touched.session).toBe(turning);
    expect(touched.effects).toEqual([
      { type: "log", level: "warn", message: "cat touched the robot while it was turning" },
    ]);
    expect(step(touched.session, ev.done(0, 400)).session.pose.facing).toBe("w");
  });

  it("re-check a suspected tile and confirm it after its last chance (default: 3 rechecks)", () => {
    let s = cleaning();
    const states: string[] = [];
    const tile = { col: 0, row: 1 };
    for (let k = 0; k < 4; k++) {
      s = {
        ...s,
        map: s.map.recheck(tile),
        inFlight: { seq: s.nextSeq, move: "w", ms: 500, sentAt: 1000 * k },
      };
      s = feed(s, [ev.hit(s.nextSeq, 1000 * k + 1, 0)]).session;
      states.push(s.map.get(tile));
    }
    expect(states).toEqual(["t", "t", "t", "x"]);
  });
});

describe("waiting for a recheck", () => {
  it("sends nothing until the back-off is over, then tries the tile again", () => {
    const s = cleaning();
    const tile = { col: 0, row: 2 };
    // the robot will face the t at (0,2); the p at (3,0) waits: re-checking in place saves the trip
    const map = TileMap.fromRows(["111p", "1111", "t111"]);
    const ledger = s.memory.ledger.record(map.index(tile), false, 500).record(3, false, 0);
    const waiting = step({ ...s, map, memory: { ...s.memory, ledger } }, ev.done(0, 600));
    expect(waiting.effects).toEqual([]);
    expect(waiting.session.waitUntil).toBe(1500);
    expect(step(waiting.session, ev.tick(1250))).toEqual({ session: waiting.session, effects: [] });
    const retry = step(waiting.session, ev.tick(1500));
    expect(movesOf(retry.effects)).toEqual([{ move: "w", ms: 500, seq: 1 }]);
    expect(retry.session.map.get(tile)).toBe("p");
    expect(retry.session.waitUntil).toBeNull();
  });
});

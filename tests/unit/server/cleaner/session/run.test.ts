import { describe, expect, it } from "vitest";
import type { Cell } from "../../../../../shared/tiles.js";
import { createSession, type Session } from "../../../../../server/cleaner/session/Session.js";
import { step } from "../../../../../server/cleaner/session/step.js";
import { ev, feed, movesOf, typesOf } from "./fixtures.js";
import { roomOf, runScripted, SETTINGS } from "./scriptedRobot.js";

const cellsOf = (rows: string[], ch: string): Cell[] =>
  rows.flatMap((r, row) => [...r].flatMap((c, col) => (c === ch ? [{ col, row }] : [])));

describe("a whole run with a scripted robot", () => {
  const world = ["....", ".x..", "...."];

  it.each(["default", "seed"] as const)(
    "%s: ends done, every free tile cleaned, the map saved",
    (strategy) => {
      const r = runScripted({ room: roomOf(4, 3), world, settings: { strategy } });
      expect(r.session.phase).toBe("done");
      expect(r.session.map.toRows()).toEqual(["1111", "1x11", "1111"]);
      expect(r.saved).toEqual(["0000", "0x00", "0000"]);
      expect(r.truth).toMatchObject({ col: 3, row: 2 });
      expect(r.session.pose).toEqual(r.truth);
      const blinks = r.effects.filter((e) => e.type === "blinker");
      expect(blinks).toEqual([
        { type: "blinker", payload: "on" },
        { type: "blinker", payload: "off" },
      ]);
      expect(r.logs).toContain("bumped into table at (1,1)");
      expect(r.session.bumps).toBe(strategy === "seed" ? 2 : 4);
      expect(r.session.moves).toBe(r.moves.length);
      expect(r.session.message).toBe(
        `the room is clean: 11 tiles in ${r.moves.length} moves, ${r.session.bumps} bumps`,
      );
    },
  );

  /** backing up to realign: a backward shorter than a tile (a planned backward is a whole tile) */
  const backings = (r: ReturnType<typeof runScripted>) =>
    r.moves.filter((m) => m.move === "s" && m.ms < SETTINGS.tileMs);

  it("re-checks from where the bump stopped it, then backs up as far as it went, and plans again", () => {
    const r = runScripted({ room: roomOf(4, 3), world, bumpElapsedMs: 180 });
    // off the grid: three rechecks resumed from 180 ms in (the rest of the move each), then one backing
    const i = r.moves.findIndex((m) => m.move === "s" && m.ms < SETTINGS.tileMs);
    expect(r.moves.slice(i - 3, i + 1).map((m) => `${m.move}${m.ms}`)).toEqual([
      "w320",
      "w320",
      "w320",
      "s180",
    ]);
    expect(backings(r)).toHaveLength(1);
    expect(r.session.phase).toBe("done");
    expect(r.session.pose).toEqual(r.truth);
    const none = runScripted({ room: roomOf(4, 3), world, bumpElapsedMs: 0 });
    expect(backings(none)).toEqual([]);
    expect(none.session.phase).toBe("done");
  });

  it("stops with R-Obstacle when the end-point is walled in, and saves no map", () => {
    // unreachable-end-6x6: two thin walls fence in the corner tile (in the scene both touch (4,4))
    const r = runScripted({
      room: roomOf(6, 6),
      world: ["......", "......", "......", "......", "....aa", "....b."],
      names: { a: "wall-a", b: "wall-b" },
    });
    expect([r.session.phase, r.session.reason]).toEqual(["stopped", "obstacle"]);
    expect(r.session.message).toBe("the end-point (5,5) cannot be reached: obstacles block every way");
    expect(r.saved).toBeNull();
    expect(r.effects.filter((e) => e.type === "blinker").at(-1)).toEqual({ type: "blinker", payload: "off" });
    expect(cellsOf(r.session.map.toRows(), "0")).toEqual([{ col: 5, row: 5 }]);
    expect(cellsOf(r.session.map.toRows(), "x")).toHaveLength(3);
  });

  it("cleans a tile a cat blocked twice once the cat has left (default); 2018 would give it up", () => {
    const cat = { col: 2, row: 1 };
    const make = () => {
      let attempts = 0;
      return (c: Cell) => (c.col === cat.col && c.row === cat.row && ++attempts <= 2 ? "cat" : null);
    };
    const ours = runScripted({ room: roomOf(4, 3), world: ["....", "....", "...."], mobile: make() });
    expect(ours.session.phase).toBe("done");
    expect(ours.logs.filter((l) => l === "bumped into cat at (2,1)")).toHaveLength(2);
    expect(ours.session.map.get(cat)).toBe("1");
    expect(ours.saved).toEqual(["0000", "0000", "0000"]);
    const seed = runScripted({
      room: roomOf(4, 3),
      world: ["....", "....", "...."],
      mobile: make(),
      settings: { strategy: "seed" },
    });
    expect(seed.session.phase).toBe("done");
    expect(seed.session.map.get(cat)).toBe("x");
  });

  it("avoids the obstacles of the saved map from the first move", () => {
    const first = runScripted({ room: roomOf(4, 3), world });
    const again = runScripted({ room: roomOf(4, 3), world, savedMap: first.saved });
    expect(again.session.phase).toBe("done");
    expect(again.session.bumps).toBe(0);
    expect(again.moves.length).toBeLessThan(first.moves.length);
  });
});

describe("the end of a run", () => {
  /** a session on a 2×1 room that has just driven onto the end tile */
  function atTheEnd(): Session {
    const room = { ...roomOf(2, 1, "e"), end: { col: 1, row: 0 } };
    const s = feed(createSession(room, SETTINGS), [
      ev.connected(true, 0),
      ev.sonar("sonar1", 0.5, 0),
      ev.temperature(20, 0),
      ev.clock("10:00:00", 0),
      ev.start(100),
      ev.done(0, 600),
    ]);
    expect(s.session.phase).toBe("returning");
    expect(s.session.arrivedAt).toBe(600);
    return s.session;
  }

  it("waits for sonar2, and a reading within startDistance completes it (R-End)", () => {
    const s = atTheEnd();
    const far = step(s, ev.sonar("sonar2", 1.5, 800));
    expect(far).toEqual({
      session: { ...s, readings: { ...s.readings, sonar2: { value: 1.5, at: 800 } } },
      effects: [],
    });
    const out = step(far.session, ev.sonar("sonar2", 0.5, 900));
    expect(out.session.phase).toBe("done");
    expect(typesOf(out.effects)).toEqual(["blinker", "saveMap", "log", "timer"]);
    expect(out.effects.at(-1)).toEqual({ type: "timer", at: null }); // done: the session needs no timer
    expect(out.session.endedAt).toBe(900);
  });

  it("saves no map after a complete run when maps are off (useMap false: neither loaded nor saved)", () => {
    const room = { ...roomOf(2, 1, "e"), end: { col: 1, row: 0 } };
    const s = feed(createSession(room, { ...SETTINGS, useMap: false }), [
      ev.connected(true, 0),
      ev.sonar("sonar1", 0.5, 0),
      ev.temperature(20, 0),
      ev.clock("10:00:00", 0),
      ev.start(100),
      ev.done(0, 600),
    ]).session;
    const out = step(s, ev.sonar("sonar2", 0.5, 900));
    expect(out.session.phase).toBe("done");
    expect(typesOf(out.effects)).toEqual(["blinker", "log", "timer"]);
  });

  it("gives up when sonar2 never sees the robot", () => {
    const s = feed(atTheEnd(), [ev.temperature(20, 5000), ev.clock("10:00:05", 5000)]).session;
    // arrived at 600: sonar2 has SENSOR_TIMEOUT_MS, to the ms, and the session's timer is due right then
    expect(s.arrivedAt).toBe(600);
    expect(step(s, ev.tick(5599))).toMatchObject({
      session: { phase: "returning" },
      effects: [{ type: "timer", at: 5600 }],
    });
    const out = step(s, ev.tick(5600));
    expect([out.session.phase, out.session.reason, out.session.message]).toEqual([
      "stopped",
      "robot-lost",
      "sonar2 does not see the robot at the end-point",
    ]);
    expect(out.effects.some((e) => e.type === "saveMap")).toBe(false);
  });

  it("ignores a sonar2 reading from before the run", () => {
    const room = { ...roomOf(2, 1, "e"), end: { col: 1, row: 0 } };
    const s = feed(createSession(room, SETTINGS), [
      ev.connected(true, 0),
      ev.sonar("sonar2", 0.5, 0),
      ev.sonar("sonar1", 0.5, 0),
      ev.temperature(20, 0),
      ev.clock("10:00:00", 0),
      ev.start(100),
      ev.done(0, 600),
    ]);
    expect(s.session.phase).toBe("returning");
  });

  it("starts the next run from the start pose, not from the end-point where the last one ended", () => {
    // the robot was carried back (or driven back by someone else): sonar1 sees it on the start pose again
    const room = { ...roomOf(3, 2), startReading: 0.5 };
    const r = runScripted({ room, world: ["...", "..."] });
    expect(r.session.phase).toBe("done");
    expect(r.session.pose).toMatchObject({ col: 2, row: 1 });
    const next = feed(r.session, [
      ev.sonar("sonar1", 0.5, 90_000),
      ev.temperature(20, 90_000),
      ev.clock("11:00:00", 90_000),
      ev.start(90_000, null, "again"),
    ]);
    expect(next.session.phase).toBe("cleaning");
    expect(next.session.pose).toEqual({ col: 0, row: 0, facing: "s" });
    expect([next.session.moves, next.session.bumps, next.session.user]).toEqual([1, 0, "alice"]);
    expect(movesOf(next.effects)[0]!.seq).toBeGreaterThan(r.moves.at(-1)!.seq);
  });

  it("keeps the facing it believes when it already has the robot on the start tile (sonar1 sees no heading)", () => {
    // a run stopped on the start tile after a turn there: the robot faces north, not the room's south
    const room = { ...roomOf(3, 2), startReading: 0.5 };
    const onStart = feed(createSession(room, SETTINGS), [ev.connected(true, 0)]).session;
    const turned = { ...onStart, pose: { col: 0, row: 0, facing: "n" as const } };
    const next = feed(turned, [
      ev.sonar("sonar1", 0.5, 1000),
      ev.temperature(20, 1000),
      ev.clock("10:00:01", 1000),
      ev.start(1000),
    ]);
    expect(next.session.phase).toBe("cleaning");
    expect(next.session.pose).toEqual({ col: 0, row: 0, facing: "n" });
  });
});

import { describe, expect, it } from "vitest";
import { TileMap } from "../../../../../server/cleaner/planner/TileMap.js";
import type { Session } from "../../../../../server/cleaner/session/Session.js";
import { step } from "../../../../../server/cleaner/session/step.js";
import { cleaning, ev, movesOf } from "./fixtures.js";
import { roomOf, runScripted, SETTINGS } from "./scriptedRobot.js";

/**
 * The default strategy drives backward where that spares turning round: over cleaned tiles, and (dearer)
 * onto uncleaned ones. A backward move is a whole tile, and a bump going backward marks the tile behind.
 */
describe("backward moves", () => {
  /**
   * At (1,0) in a 3×4 room with only (0,0) left to clean, the turn in flight about to end facing e: (0,0)
   * is then one move back (2), or two turns and a move away (3).
   */
  const facingAway = (): Session => ({
    ...cleaning(),
    map: TileMap.fromRows(["011", "111", "111", "111"]),
    pose: { col: 1, row: 0, facing: "s" },
    inFlight: { seq: 0, move: "a", ms: 300, sentAt: 100 },
  });

  it("go one tile backward for a whole tile's time, and move the pose back when it is done", () => {
    const turned = step(facingAway(), ev.done(0, 400));
    expect(turned.session.pose).toEqual({ col: 1, row: 0, facing: "e" });
    expect(movesOf(turned.effects)).toEqual([{ move: "s", ms: 500, seq: 1 }]);
    expect(turned.session.plan).toEqual([{ col: 0, row: 0 }]);
    const back = step(turned.session, ev.done(1, 900));
    expect(back.session.pose).toEqual({ col: 0, row: 0, facing: "e" });
    expect(back.session.map.get({ col: 0, row: 0 })).toBe("1");
    // the room is clean: on to the end-point
    expect(back.session.phase).toBe("returning");
  });

  it("never back onto an uncleaned tile with reverseIntoUnknown false (a robot with a front bumper only)", () => {
    const frontOnly = cleaning({ reverseIntoUnknown: false });
    const session = { ...facingAway(), strategy: frontOnly.strategy, settings: frontOnly.settings };
    const turned = step(session, ev.done(0, 400));
    expect(turned.session.pose).toEqual({ col: 1, row: 0, facing: "e" });
    // the uncleaned (0,0) is behind: turn round to it instead of reversing into what nobody has seen
    const moves = movesOf(turned.effects);
    expect(moves).toHaveLength(1);
    expect(["a", "d"]).toContain(moves[0]?.move);
    expect(moves[0]).toMatchObject({ ms: 300, seq: 1 });
  });

  it("keep backing over cleaned tiles with reverseIntoUnknown false", () => {
    const world = ["......", "..x...", "......", "....x.", "......"];
    const r = runScripted({ room: roomOf(6, 5), world, settings: { reverseIntoUnknown: false } });
    expect(r.session.phase).toBe("done");
    expect(r.session.pose).toEqual(r.truth);
  });

  it("mark the tile behind when going backward hits something, and move forward onto the tile again", () => {
    const turned = step(facingAway(), ev.done(0, 400)).session;
    const hit = step(turned, ev.hit(1, 520, 120, "cat"));
    expect(hit.session.map.get({ col: 0, row: 0 })).toBe("t");
    expect(hit.session.bumps).toBe(1);
    expect(hit.effects[0]).toMatchObject({ message: "bumped into cat at (0,0)" });
    expect(movesOf(hit.effects)).toEqual([{ move: "w", ms: 120, seq: 2 }]);
    expect(hit.session.backing).toEqual({ move: "w", remainingMs: 120, failures: 0, retryAt: null });
    // moving back onto its tile is no move forward: the pose stays
    const aligned = step(hit.session, ev.done(2, 640));
    expect(aligned.session.backing).toBeNull();
    expect(aligned.session.pose).toEqual({ col: 1, row: 0, facing: "e" });
    // the tile behind is only suspected: what is in the way there is re-checked head on, not backward
    expect(movesOf(aligned.effects).every((m) => m.move !== "s")).toBe(true);
  });

  it("keep dead reckoning and the robot's true pose together over a whole run with backward moves", () => {
    const world = ["......", "..x...", "......", "....x.", "......"];
    for (const bumpElapsedMs of [0, 180]) {
      const r = runScripted({ room: roomOf(6, 5), world, bumpElapsedMs });
      const backward = r.moves.filter((m) => m.move === "s" && m.ms === SETTINGS.tileMs);
      expect(backward.length).toBeGreaterThan(0);
      expect(r.session.phase).toBe("done");
      expect(r.session.pose).toEqual(r.truth);
      // every free tile entered, no furniture tile
      expect(r.visited).toEqual(world.map((row) => row.replace(/\./g, "1").replace(/x/g, "0")));
    }
  });

  it("never drives the seed backward: 2018 planned forward moves and turns only", () => {
    const world = ["......", "..x...", "......", "....x.", "......"];
    const r = runScripted({ room: roomOf(6, 5), world, settings: { strategy: "seed" } });
    expect(r.moves.filter((m) => m.move === "s" && m.ms === SETTINGS.tileMs)).toEqual([]);
  });
});

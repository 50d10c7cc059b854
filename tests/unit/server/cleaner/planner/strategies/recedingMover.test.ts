import { describe, expect, it } from "vitest";
import { ObstacleLedger } from "../../../../../../server/cleaner/planner/ObstacleLedger.js";
import type { Pose } from "../../../../../../shared/tiles.js";
import { recedingMoverClearsAt } from "../../../../../../server/cleaner/planner/strategies/recedingMover.js";

const TILE_MS = 500;
const EAST = 1;
const WEST = 3;

/** A 10×3 room's ledger with a ball bumped at (col, row) at `at`, `elapsedMs` into the move, from `facing`. */
function hits(list: Array<[col: number, row: number, at: number, elapsedMs: number, facing?: number]>) {
  let ledger = ObstacleLedger.empty(30, 10);
  for (const [col, row, at, elapsedMs, facing = EAST] of list)
    ledger = ledger.record(row * 10 + col, false, at, "ball", { elapsedMs, facing });
  return ledger.sawMove("ball");
}

/** recedingMoverClearsAt in that room for a robot at `pose` at `now`, trusting 20 s of rolling unless told. */
function clearsAt(ledger: ObstacleLedger, pose: Pose, now: number, horizonMs = 20_000): number | null {
  return recedingMoverClearsAt(ledger, 10, pose, now, TILE_MS, horizonMs);
}

describe("recedingMoverClearsAt (a ball rolling away along the robot's heading)", () => {
  // edges at 1 + 220/500 = 1.44 (t = 0) and 3 + 190/500 = 3.38 (t = 4850): 0.4 tiles a second east
  const rolling = hits([
    [1, 1, 0, 220],
    [3, 1, 4850, 190],
  ]);
  const robot: Pose = { col: 2, row: 1, facing: "e" };

  it("tells when the tile ahead is clear from two bumps of the ball's near edge", () => {
    // the robot on (2,1) facing e: (3,1) is clear once the edge is past 4, 1.55 s after the last bump
    expect(clearsAt(rolling, robot, 5000)).toBeCloseTo(4850 + 0.62 / 0.0004, 6);
    // from (3,1) the next tile waits for the edge past 5
    expect(clearsAt(rolling, { ...robot, col: 3 }, 6500)).toBeCloseTo(4850 + 1.62 / 0.0004, 6);
    // once the edge is predicted past the tile ahead, nothing holds the robot up
    expect(clearsAt(rolling, robot, 9000)).toBe(null);
  });

  it("holds nothing up for an object met head-on, on one tile, off the robot's line, or not moving", () => {
    // the edge came closer: rolling at the robot
    const headOn = hits([
      [5, 1, 0, 100],
      [3, 1, 3000, 100],
    ]);
    expect(clearsAt(headOn, robot, 3100)).toBe(null);
    // bumped twice on one tile (a ball rolling across the heading): no speed along it
    const across = hits([
      [3, 1, 0, 100],
      [3, 1, 3000, 100],
    ]);
    expect(clearsAt(across, robot, 3100)).toBe(null);
    // on another row, or from the other side
    expect(clearsAt(rolling, { ...robot, row: 0 }, 5000)).toBe(null);
    const west = hits([
      [1, 1, 0, 220, WEST],
      [3, 1, 4850, 190, WEST],
    ]);
    expect(clearsAt(west, robot, 5000)).toBe(null);
    // an object not known to move is furniture until it is
    const still = ObstacleLedger.empty(30, 10)
      .record(11, false, 0, "box", { elapsedMs: 220, facing: EAST })
      .record(13, false, 4850, "box", { elapsedMs: 190, facing: EAST });
    expect(clearsAt(still, robot, 5000)).toBe(null);
  });

  it("trusts the rolling no further than the horizon after the last bump (a ball turns)", () => {
    expect(clearsAt(rolling, robot, 5000, 1000)).toBe(null);
  });
});

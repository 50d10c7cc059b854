import { describe, expect, it } from "vitest";
import type { Cell } from "../../../../../shared/tiles.js";
import { ballAt, reachableFrom } from "./generatedRooms.js";
import { runScripted, roomOf, type ScriptResult } from "./scriptedRobot.js";

/**
 * Moves of the 2018 seed strategy and ours with the scripted robot, on the shapes of the shared scenes
 * (../shared/scenes, robot at (0,0) facing s unless told, end at the bottom right). Two kinds of bump: the
 * robot stops at once (elapsedMs 0, what our sim reports for furniture on the tile grid) or half a tile in
 * (250 ms). The seed backs up after every bump, for the time the move ran (0 ms when it stopped at once),
 * as 2018's cleaner did; ours only when it must, from part-way into a tile. The 2018 replay of astar.pl:
 * 86 moves on empty-8x8, 88 on seed-empty-8x8, 197 moves and 16 bumps on fixed-8x8, 79 moves to give up on
 * unreachable-end-6x6.
 */
interface Shape {
  world: string[];
  facing?: "n" | "s";
  mobile?: (c: Cell, now: number) => string | null;
}
const SHAPES: Record<string, Shape> = {
  "empty-8x8": { world: Array<string>(8).fill("........") },
  "seed-empty-8x8": { world: Array<string>(8).fill("........"), facing: "n" },
  // table x2 y2 2×2, shelf x5 y0 1×3, plant x6 y5 1×1
  "fixed-8x8": {
    world: [".....S..", ".....S..", "..TT.S..", "..TT....", "........", "......P.", "........", "........"],
  },
  // wall-a along the top of (4,4),(5,4), wall-b down the left of (4,4),(4,5): the end (5,5) is cut off
  "unreachable-end-6x6": { world: ["......", "......", "......", "......", "....AA", "....B."] },
  // a 2×1 table, and a ball 0.6 wide rolling along row 5 from x 1.2 to 6.2 at 0.4 tiles/s
  "mobile-8x8": {
    world: ["........", "........", "........", "...TT...", "........", "........", "........", "........"],
    mobile: (c, now) => ballAt({ row: 5, from: 1.2, to: 6.2, speed: 0.4 }, c, now),
  },
};
const NAMES = { S: "shelf", T: "table", P: "plant", A: "wall-a", B: "wall-b" };

const runs = Object.entries(SHAPES).flatMap(([scene, shape]) =>
  [0, 250].flatMap((bumpElapsedMs) =>
    (["seed", "default"] as const).map((strategy) => {
      const room = roomOf(shape.world[0]!.length, shape.world.length, shape.facing ?? "s");
      const r = runScripted({
        room,
        world: shape.world,
        names: NAMES,
        bumpElapsedMs,
        ...(shape.mobile ? { mobile: shape.mobile, mobileElapsedMs: 130 } : {}),
        settings: { strategy },
      });
      return { scene, bumpElapsedMs, strategy, r };
    }),
  ),
);
const find = (scene: string, strategy: string, bumpElapsedMs: number): ScriptResult =>
  runs.find((x) => x.scene === scene && x.strategy === strategy && x.bumpElapsedMs === bumpElapsedMs)!.r;
/** the moves the robot was asked to make: not the halt a stop sends */
const driving = (r: ScriptResult) => r.moves.filter((m) => m.move !== "h").length;

describe("moves per strategy on the shared scenes", () => {
  it.each(
    runs.map(
      (x) =>
        [
          `${x.strategy} on ${x.scene}, bumps ${x.bumpElapsedMs} ms in: ${driving(x.r)} moves, ${x.r.session.bumps} bumps`,
          x,
        ] as const,
    ),
  )("%s: every reachable tile cleaned", (_name, { scene, r }) => {
    const { world } = SHAPES[scene]!;
    const reachable = reachableFrom(world);
    expect(reachable.filter((c) => r.visited[c.row]![c.col] !== "1")).toEqual([]);
    if (scene === "unreachable-end-6x6") {
      expect([r.session.phase, r.session.reason]).toEqual(["stopped", "obstacle"]);
      return;
    }
    expect(r.session.phase).toBe("done");
    // no free tile believed blocked for good
    expect(reachable.filter((c) => r.session.map.get(c) === "x")).toEqual([]);
  });

  it.each([0, 250])(
    "seed reproduces the 2018 figures exactly, a backing move after each bump (bumps %i ms in)",
    (ms) => {
      expect(driving(find("empty-8x8", "seed", ms))).toBe(86);
      expect(driving(find("seed-empty-8x8", "seed", ms))).toBe(88);
      const fixed = find("fixed-8x8", "seed", ms);
      expect([driving(fixed), fixed.session.bumps]).toEqual([197, 16]);
      // one backward per bump, sent even when the robot never left its tile (0 ms)
      expect(fixed.moves.filter((m) => m.move === "s")).toHaveLength(16);
      expect(fixed.moves.filter((m) => m.move === "s").every((m) => m.ms === ms)).toBe(true);
      expect(driving(find("unreachable-end-6x6", "seed", ms))).toBe(79);
    },
  );

  it.each([0, 250])("default is never worse than the seed on an empty room (bumps %i ms in)", (ms) => {
    for (const scene of ["empty-8x8", "seed-empty-8x8"])
      expect(driving(find(scene, "default", ms))).toBeLessThanOrEqual(driving(find(scene, "seed", ms)));
  });

  it.each([0, 250])("default needs at most 0.6× the seed's moves with furniture (bumps %i ms in)", (ms) => {
    expect(driving(find("fixed-8x8", "default", ms))).toBeLessThanOrEqual(
      0.6 * driving(find("fixed-8x8", "seed", ms)),
    );
    expect(driving(find("fixed-8x8", "default", ms))).toBeLessThanOrEqual(118);
    // one round of rechecks per object, not per tile: fewer bumps than 2018's two per furniture tile
    expect(find("fixed-8x8", "default", ms).session.bumps).toBeLessThan(
      find("fixed-8x8", "seed", ms).session.bumps,
    );
  });

  it.each([0, 250])(
    "default beats the seed with a ball rolling through, and where the end is cut off (bumps %i ms in)",
    (ms) => {
      expect(driving(find("mobile-8x8", "default", ms))).toBeLessThan(
        0.75 * driving(find("mobile-8x8", "seed", ms)),
      );
      expect(driving(find("unreachable-end-6x6", "default", ms))).toBeLessThanOrEqual(
        (ms === 0 ? 0.6 : 0.7) * driving(find("unreachable-end-6x6", "seed", ms)),
      );
    },
  );

  it("default sweeps unreachable-end-6x6 looking at the end-point's neighbours on the way: no trip back", () => {
    // 2018: 79. Ours bumps wall-b from (3,5) on its way up column 3 and re-checks it there, meets wall-a on
    // the grid at (4,4) and (5,4) (fixed: no recheck), and sweeps the rest of column 5 backward: 46
    const r = find("unreachable-end-6x6", "default", 0);
    expect(driving(r)).toBeLessThanOrEqual(47);
    expect(r.session.bumps).toBeLessThanOrEqual(5);
  });
});

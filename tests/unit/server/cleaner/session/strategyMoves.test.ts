import { describe, expect, it } from "vitest";
import { runScripted, roomOf, type ScriptResult } from "./scriptedRobot.js";

/**
 * Moves of the 2018 seed strategy and ours with the scripted robot, on the shapes of the shared scenes
 * (../shared/scenes: empty-8x8 and fixed-8x8, robot at (0,0) facing s, end (7,7)). Two kinds of bump: the
 * robot stops at once (elapsedMs 0, what our sim reports for furniture on the tile grid, no backing up),
 * or half a tile in (250 ms, then backs up: 2018's padded obstacles). 2018's reference for the seed: 86
 * moves on empty-8x8, 197 moves and 16 bumps on fixed-8x8.
 */
const SCENES = {
  "empty-8x8": Array<string>(8).fill("........"),
  // table x2 y2 2×2, shelf x5 y0 1×3, plant x6 y5 1×1
  "fixed-8x8": [
    ".....S..",
    ".....S..",
    "..TT.S..",
    "..TT....",
    "........",
    "......P.",
    "........",
    "........",
  ],
} as const;
const NAMES = { S: "shelf", T: "table", P: "plant" };

type Variant = { label: string; strategy: "seed" | "default"; maxRechecks?: number };
const VARIANTS: Variant[] = [
  { label: "seed", strategy: "seed" },
  { label: "default", strategy: "default" },
  { label: "default, maxRechecks 1", strategy: "default", maxRechecks: 1 },
];

const runs = Object.entries(SCENES).flatMap(([scene, world]) =>
  [0, 250].flatMap((bumpElapsedMs) =>
    VARIANTS.map((v) => {
      const settings = { strategy: v.strategy, ...(v.maxRechecks ? { maxRechecks: v.maxRechecks } : {}) };
      const r = runScripted({ room: roomOf(8, 8), world: [...world], names: NAMES, bumpElapsedMs, settings });
      return { scene, bumpElapsedMs, variant: v.label, r };
    }),
  ),
);
const find = (scene: string, variant: string, bumpElapsedMs: number): ScriptResult =>
  runs.find((x) => x.scene === scene && x.variant === variant && x.bumpElapsedMs === bumpElapsedMs)!.r;

describe("moves per strategy on the shared scenes", () => {
  it.each(
    runs.map(
      (x) =>
        [
          `${x.variant} on ${x.scene}, bumps ${x.bumpElapsedMs} ms in: ${x.r.moves.length} moves, ${x.r.session.bumps} bumps`,
          x,
        ] as const,
    ),
  )("%s", (_name, { scene, r }) => {
    const world = SCENES[scene as keyof typeof SCENES];
    expect(r.session.phase).toBe("done");
    // every free tile cleaned, every furniture tile known
    expect(r.session.map.toRows()).toEqual(
      world.map((row) => row.replace(/\./g, "1").replace(/[STP]/g, "x")),
    );
  });

  it("seed: 86 moves on the empty room, as in 2018; 16 bumps with the furniture, as in 2018", () => {
    expect(find("empty-8x8", "seed", 0).moves).toHaveLength(86);
    expect(find("fixed-8x8", "seed", 0).session.bumps).toBe(16);
  });

  it("default is never worse on the empty room", () => {
    expect(find("empty-8x8", "default", 0).moves.length).toBeLessThanOrEqual(
      find("empty-8x8", "seed", 0).moves.length,
    );
  });

  it.each([0, 250])(
    "default beats the seed with furniture on the same recheck budget (bumps %i ms in)",
    (ms) => {
      const seed = find("fixed-8x8", "seed", ms);
      const ours = find("fixed-8x8", "default, maxRechecks 1", ms);
      expect(ours.session.bumps).toBe(seed.session.bumps);
      expect(ours.moves.length).toBeLessThan(seed.moves.length * 0.9);
    },
  );
});

import { describe, expect, it } from "vitest";
import { runPlannerMicro, type MicroResult } from "../../../../bench/plannerMicro.js";
import { generateScene, type SceneKind } from "./generatedScenes.js";

/**
 * Both strategies on generated scenes in the real simulator's World (pure: no sockets, no clock), where
 * furniture may stand off the tile grid and be as small as a tenth of a tile: what the scripted robot of
 * generatedRooms.test.ts cannot model. Ground truth is the World's visited grid.
 */
const KINDS: SceneKind[] = ["grid", "off-grid", "tiny", "ball"];
const cases = KINDS.flatMap((kind) =>
  Array.from({ length: 20 }, (_, i) => generateScene(i + 1, kind))
    .filter((scene) => kind !== "ball" || scene.movingObstacles.length > 0)
    .map((scene) => ({
      kind,
      scene,
      ours: runPlannerMicro(scene, "default"),
      seed: runPlannerMicro(scene, "seed"),
    })),
);
const total = (rs: MicroResult[]) => rs.reduce((n, r) => n + r.moves, 0);

describe("generated scenes in the simulator", () => {
  it.each(cases.map((c) => [`${c.scene.name} (${c.scene.room.cols}×${c.scene.room.rows})`, c] as const))(
    "%s: every reachable tile cleaned, and the run ends",
    (_name, { ours, seed }) => {
      expect(ours.cells.cleaned).toBe(ours.cells.reachable);
      expect(["done", "stopped"]).toContain(ours.outcome);
      expect(seed.capped).toBe(false);
    },
  );

  it.each(["grid", "off-grid", "ball"] as const)(
    "%s: fewer moves than the seed in every room, ≤ 0.6× in all",
    (kind) => {
      const mine = cases.filter((c) => c.kind === kind);
      expect(mine.length).toBeGreaterThan(12);
      for (const c of mine) expect(c.ours.moves, c.scene.name).toBeLessThan(c.seed.moves);
      expect(total(mine.map((c) => c.ours))).toBeLessThanOrEqual(0.6 * total(mine.map((c) => c.seed)));
    },
  );

  it("tiny: one small object costs its rechecks and may split a lane: within 5% of the seed in every room", () => {
    // the seed meets a tenth-of-a-tile box as cheaply as anything; ours re-checks it three times where it
    // stands and may have to sweep round it. Known: 2 rooms of these 20 come out 0.4% and 4% worse than the seed.
    const mine = cases.filter((c) => c.kind === "tiny");
    for (const c of mine) expect(c.ours.moves, c.scene.name).toBeLessThanOrEqual(1.05 * c.seed.moves);
    expect(total(mine.map((c) => c.ours))).toBeLessThanOrEqual(0.9 * total(mine.map((c) => c.seed)));
  });
});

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
    .map((scene) => ({ kind, scene })),
);
type Case = (typeof cases)[number];

/** Both strategies' runs of a scene, made inside the first `it` that needs them (so `-t` picks a scene). */
const runs = new Map<Case, { ours: MicroResult; seed: MicroResult }>();
function runsOf(c: Case): { ours: MicroResult; seed: MicroResult } {
  let r = runs.get(c);
  if (!r)
    runs.set(c, (r = { ours: runPlannerMicro(c.scene, "default"), seed: runPlannerMicro(c.scene, "seed") }));
  return r;
}
const total = (rs: MicroResult[]) => rs.reduce((n, r) => n + r.moves, 0);

describe("generated scenes in the simulator", () => {
  it.each(cases.map((c) => [`${c.scene.name} (${c.scene.room.cols}×${c.scene.room.rows})`, c] as const))(
    "%s: every reachable tile cleaned, and the run ends",
    (_name, c) => {
      const { ours, seed } = runsOf(c);
      expect(ours.cells.cleaned).toBe(ours.cells.reachable);
      expect(["done", "stopped"]).toContain(ours.outcome);
      expect(seed.capped).toBe(false);
    },
  );

  it.each([
    ["grid", 1],
    ["off-grid", 3],
    ["tiny", 3],
  ] as const)(
    "%s: a static object costs at most %i recheck(s) in all, however many of its tiles were met",
    (kind, most) => {
      // each tile's first bump is discovery, a later one a recheck: one round per object (RecheckPolicy),
      // once on the grid, maxRechecks off it (a plant and a ball that is back by chance look the same)
      const mine = cases.filter((c) => c.kind === kind);
      for (const c of mine)
        for (const [object, n] of Object.entries(runsOf(c).ours.rechecksByObject))
          expect(n, `${c.scene.name}: ${object}`).toBeLessThanOrEqual(most);
      const met = mine.flatMap((c) => Object.values(runsOf(c).ours.rechecksByObject));
      expect(met.length).toBeGreaterThan(10);
    },
  );

  it.each(["grid", "off-grid", "ball"] as const)(
    "%s: fewer moves than the seed in every room, ≤ 0.6× in all",
    (kind) => {
      const mine = cases.filter((c) => c.kind === kind);
      expect(mine.length).toBeGreaterThan(12);
      for (const c of mine) expect(runsOf(c).ours.moves, c.scene.name).toBeLessThan(runsOf(c).seed.moves);
      const [ours, seed] = [total(mine.map((c) => runsOf(c).ours)), total(mine.map((c) => runsOf(c).seed))];
      expect(ours).toBeLessThanOrEqual(0.6 * seed);
    },
  );

  it("tiny: one small object costs its rechecks and may split a lane: within 5% of the seed in every room", () => {
    // the seed meets a tenth-of-a-tile box as cheaply as anything; ours re-checks it three times where it
    // stands and may have to sweep round it. Known: 2 rooms of these 20 come out 0.4% and 4% worse than the seed.
    const mine = cases.filter((c) => c.kind === "tiny");
    for (const c of mine)
      expect(runsOf(c).ours.moves, c.scene.name).toBeLessThanOrEqual(1.05 * runsOf(c).seed.moves);
    const [ours, seed] = [total(mine.map((c) => runsOf(c).ours)), total(mine.map((c) => runsOf(c).seed))];
    expect(ours).toBeLessThanOrEqual(0.9 * seed);
  });
});

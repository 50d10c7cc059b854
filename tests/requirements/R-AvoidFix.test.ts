import { describe, expect, it } from "vitest";
import { publicScene, reqScene, systemPerTest, tilesWith } from "./support.js";

/**
 * R-AvoidFix: avoid fixed obstacles. The cleaner does not know the furniture: it bumps into it, backs up to
 * realign with the tiles (report §2.2), marks the tile, plans around it, and still cleans every reachable
 * tile. Asserted on the sim's ground truth: where the robot's centre went, where it ended, what it hit.
 */
describe("R-AvoidFix", () => {
  const boot = systemPerTest();

  it("bumps into furniture it does not know, marks only real obstacles, and cleans around them", async () => {
    const sys = await boot({ scene: publicScene("fixed-8x8") });
    await sys.ready();
    const end = await sys.runToEnd();
    expect(end.phase, end.message ?? "").toBe("done");
    const truth = sys.truth();
    expect(truth.cleaned).toBe(56);
    // the robot's centre never entered a tile the furniture stands on (whole-tile obstacles here)
    const intoFurniture = tilesWith(truth.visited, "1", (c, r) => truth.blocked(c, r));
    expect(intoFurniture).toEqual([]);
    // it learnt the furniture by bumping into it; no tile it believes blocked is free
    expect(sys.rec.collisions.length).toBeGreaterThan(0);
    expect(new Set(sys.rec.collisions.map((c) => c.object))).toEqual(new Set(["table", "shelf", "plant"]));
    const marked = tilesWith(end.map, "x");
    for (const k of marked) {
      const [c, r] = k.split(",").map(Number) as [number, number];
      expect(truth.blocked(c, r), `(${k}) marked x`).toBe(true);
    }
    // bounded: per obstacle tile one bump and at most three failed re-checks (the default maxRechecks)
    expect(end.bumps).toBeLessThanOrEqual(4 * marked.length);
  });

  it("backs up after a bump into furniture off the tile grid, and stays aligned to the end", async () => {
    // a chair, a stool and a table at fractional positions: the robot gets part-way into a tile before the
    // bump, so it must back up exactly as far as it went
    const sys = await boot({ scene: reqScene("chairs-6x6") });
    await sys.ready();
    const end = await sys.runToEnd();
    expect(end.phase, end.message ?? "").toBe("done");
    const truth = sys.truth();
    expect(truth.cleaned).toBe(truth.reachable.count);
    const partWay = sys.rec.collisions.filter((c) => (c.elapsedMs ?? 0) > 0);
    expect(partWay.length).toBeGreaterThan(0);
    expect(sys.rec.moves.filter((m) => m.move === "s").length).toBeGreaterThanOrEqual(partWay.length);
    // dead reckoning and ground truth agree at the end: centred on the end tile, facing a tile direction
    expect(truth.pose).toMatchObject({ x: 5.5, y: 5.5, col: 5, row: 5 });
    expect(truth.pose.heading % 90).toBe(0);
    expect(end.pose).toMatchObject({ col: 5, row: 5, facing: truth.pose.facing });
    expect(
      tilesWith(end.map, "x", (c, r) => !truth.blocked(c, r)),
      "marked x, but free floor",
    ).toEqual([]);
  });
});

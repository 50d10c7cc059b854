import { readFile } from "node:fs/promises";
import path from "node:path";
import { describe, expect, it } from "vitest";
import type { RobotState } from "../../shared/state.js";
import { publicScene, reqScene, systemPerTest, tilesWith } from "./support.js";

/**
 * R-AvoidMobile: avoid mobile obstacles (balls, cats, a bag left on the floor), re-checking suspected tiles:
 * a bumped tile becomes t (obstacle just met), later p (possible obstacle, re-checked) and is cleaned once
 * the obstacle has gone, instead of being given up for good (report §2.2.1). Ground truth: the sim's
 * visited grid covers every reachable tile, also the ones an obstacle stood on for a while.
 */
describe("R-AvoidMobile", () => {
  const boot = systemPerTest();

  /** the states of tile (col,row) in the published maps, in order, repeats dropped */
  const history = (states: RobotState[], col: number, row: number): string => {
    let out = "";
    for (const s of states) {
      const ch = s.map[row]?.[col] ?? "?";
      if (!out.endsWith(ch)) out += ch;
    }
    return out;
  };

  it("bumps into a cat, marks the tile t, re-checks it as p once the cat walked on, and cleans it", async () => {
    // the cat strolls along row 3 from the left wall at 0.2 tiles/s: it is still on (0,3) when the first lane
    // gets there (1.5 s), and off it after 4.5 s
    const sys = await boot({ scene: reqScene("cat-6x6") });
    await sys.ready();
    const end = await sys.runToEnd();
    expect(end.phase, end.message ?? "").toBe("done");
    expect(sys.rec.collisions.filter((c) => c.object === "cat").length).toBeGreaterThan(0);
    const first = sys.rec.logged(/^bumped into cat at \(0,3\)$/)[0];
    expect(first?.data).toMatchObject({ col: 0, row: 3, tile: "t" });
    expect(history(sys.rec.states, 0, 3)).toMatch(/^0t.*p.*1/);
    const truth = sys.truth();
    expect(truth.visited[3]?.[0]).toBe("1");
    expect(truth.cleaned).toBe(36);
    expect(tilesWith(end.map, "x")).toEqual([]);
  });

  it("cleans the tile of a bag left on the floor for 20 s once it is taken away", async () => {
    const sys = await boot({ scene: reqScene("bag-6x6") });
    await sys.ready();
    const end = await sys.runToEnd();
    expect(end.phase, end.message ?? "").toBe("done");
    expect(sys.rec.collisions.some((c) => c.object === "bag")).toBe(true);
    expect(history(sys.rec.states, 1, 3)).toMatch(/^0t.*1$/);
    const truth = sys.truth();
    expect(truth.visited[3]?.[1]).toBe("1");
    expect(truth.cleaned).toBe(truth.reachable.count);
    // the table stays an obstacle; the bag's tile does not
    expect(end.map[3]?.[1]).toBe("1");
  });

  // The ball sweeps row 6 from x 6 to 10 and back every 6.3 s: the tiles it crosses are free floor most of
  // the time. A tile the robot has cleaned is known free; a bump into the ball there must not end as an x
  // in the saved map, or the next run (R-Map) would never clean it again.
  it("cleans every tile of the 2018 example room, and saves no obstacle where only its ball goes", async () => {
    // the 2018 player starts 4.3 tiles down sonar1's beam: that is this room's start point
    const sys = await boot({ scene: "sim/scenes/legacy/example-2018.js", startDistance: 5 });
    await sys.ready();
    const end = await sys.runToEnd();
    expect(end.phase, end.message ?? "").toBe("done");
    const truth = sys.truth();
    expect(truth.reachable.count).toBe(242);
    expect(truth.cleaned).toBe(242);
    const saved = JSON.parse(await readFile(path.join(sys.t.mapsDir, "example-2018.json"), "utf8")) as {
      cells: string[];
    };
    const phantom = tilesWith(saved.cells, "x", (c, r) => !truth.blocked(c, r));
    expect(phantom, "saved as obstacles, but free floor").toEqual([]);
  });

  it("cleans all 62 reachable tiles of mobile-8x8, the ball rolling through row 5", async () => {
    const sys = await boot({ scene: publicScene("mobile-8x8") });
    await sys.ready();
    const end = await sys.runToEnd();
    expect(end.phase, end.message ?? "").toBe("done");
    const truth = sys.truth();
    expect(truth.reachable.count).toBe(62);
    expect(truth.cleaned).toBe(62);
    // no tile is believed blocked but the table's
    expect(
      tilesWith(end.map, "x", (c, r) => !truth.blocked(c, r)),
      "marked x, but free floor",
    ).toEqual([]);
  });
});

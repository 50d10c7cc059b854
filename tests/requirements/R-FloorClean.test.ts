import { describe, expect, it } from "vitest";
import { publicScene, reqScene, systemPerTest, tilesWith } from "./support.js";

/**
 * R-FloorClean: clean every reachable tile of the room. Whole runs to done; "reachable" is the sim's
 * ground truth (the scene's free tiles connected to the start), "cleaned" is where the robot's centre really
 * went (the sim's visited grid), not what the cleaner believes.
 */
describe("R-FloorClean", () => {
  const boot = systemPerTest();

  it.each([
    ["an empty room", publicScene("empty-8x8")],
    ["a furnished room", "sim/scenes/furnished-10x10.json"],
    ["an L-shaped room", "sim/scenes/l-shaped-10x8.json"],
  ])("cleans every reachable tile of %s, then is done", async (_what, scene) => {
    const sys = await boot({ scene });
    await sys.ready();
    const end = await sys.runToEnd();
    expect(end.phase, end.message ?? "").toBe("done");
    expect(end.message).toMatch(/^the room is clean/);
    expect(end.progress).toBe(1);
    const truth = sys.truth();
    const missed = tilesWith(truth.reachable.rows, "1", (c, r) => truth.visited[r]?.[c] !== "1");
    expect(missed, "reachable tiles the robot never entered").toEqual([]);
    expect(truth.cleaned).toBe(truth.reachable.count);
    // the cleaner's belief agrees: every reachable tile is clean on the published map
    const believed = tilesWith(truth.reachable.rows, "1", (c, r) => end.map[r]?.[c] !== "1");
    expect(believed, "reachable tiles not clean on the cleaner's map").toEqual([]);
  });

  it("leaves the tiles of a closet nobody can enter, cleans the rest, and is done", async () => {
    const sys = await boot({ scene: reqScene("pocket-8x8") });
    await sys.ready();
    const end = await sys.runToEnd();
    expect(end.phase, end.message ?? "").toBe("done");
    const truth = sys.truth();
    expect(truth.cleaned).toBe(truth.reachable.count);
    // the closet behind closet-side and closet-front (columns 5-7, rows 0-1): free floor, but enclosed
    const closet = ["5,0", "6,0", "7,0", "5,1", "6,1", "7,1"];
    for (const k of closet) expect(tilesWith(truth.reachable.rows, "1")).not.toContain(k);
    expect(closet.filter((k) => tilesWith(truth.visited, "1").includes(k))).toEqual([]);
    expect(truth.reachable.count).toBe(46);
  });
});

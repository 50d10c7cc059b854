import { existsSync } from "node:fs";
import path from "node:path";
import { describe, expect, it } from "vitest";
import { publicScene, systemPerTest, tilesWith } from "./support.js";

/**
 * R-Obstacle: stop when an obstacle makes the end-point unreachable. In unreachable-end-6x6 two thin walls
 * close the corner tile (5,5) off: the robot cleans everything it can reach, finds every way to the
 * end-point blocked (after re-checking the tiles it bumped), and stops with the reason; no map is saved.
 */
describe("R-Obstacle", () => {
  const boot = systemPerTest();

  it("cleans what it can reach, then stops: the end-point cannot be reached", async () => {
    const sys = await boot({ scene: publicScene("unreachable-end-6x6") });
    await sys.ready();
    const end = await sys.runToEnd();
    expect(end).toMatchObject({
      phase: "stopped",
      reason: "obstacle",
      message: "the end-point (5,5) cannot be reached: obstacles block every way",
    });
    const truth = sys.truth();
    expect(truth.reachable.count).toBe(32);
    expect(truth.cleaned).toBe(32);
    expect(truth.visited[5]?.[5]).toBe("0");
    // the cleaner learnt the walls by bumping into them: every tile it marked is really blocked
    const marked = tilesWith(end.map, "x");
    expect(marked.length).toBeGreaterThan(0);
    for (const k of marked) {
      const [c, r] = k.split(",").map(Number) as [number, number];
      expect(truth.blocked(c, r), `(${k}) marked x`).toBe(true);
    }
    expect(sys.rec.collisions.length).toBeGreaterThan(0);
    expect(sys.rec.collisions.every((c) => ["wall-a", "wall-b"].includes(c.object))).toBe(true);
    // halted for good, lamp off, no map
    expect(sys.rec.moves.at(-1)?.move).toBe("h");
    await sys.t.runFor(1000);
    const pose = sys.world().pose();
    await sys.t.runFor(5000);
    expect(sys.world().pose()).toEqual(pose);
    expect(sys.now()?.lamp).toBe("off");
    expect(existsSync(path.join(sys.t.mapsDir, "unreachable-end-6x6.json"))).toBe(false);
  });
});

import { describe, expect, it } from "vitest";
import { ballAt, generateRoom, type GeneratedRoom } from "./generatedRooms.js";
import { runScripted, roomOf, type ScriptResult } from "./scriptedRobot.js";

/**
 * The default strategy on generated furnished rooms (6 to 14 tiles a side, boxes of 1 to 3 tiles a side),
 * with and without a ball rolling along a row, bumps stopping the robot at once (furniture on the grid)
 * or half a tile in (then it backs up): so that the gains hold for rooms nobody tuned for, not only for
 * the public scenes. The seed (2018) runs the same rooms for comparison.
 */
const FURNISHED = Array.from({ length: 60 }, (_, i) => generateRoom(i + 1));
const WITH_BALL = Array.from({ length: 80 }, (_, i) => generateRoom(i + 1, true)).filter(
  (g) => g.ball !== null,
);

function run(g: GeneratedRoom, strategy: "default" | "seed", bumpElapsedMs: number): ScriptResult {
  const ball = g.ball;
  return runScripted({
    room: roomOf(g.cols, g.rows),
    world: g.world,
    names: g.names,
    bumpElapsedMs,
    ...(ball ? { mobile: (c, now) => ballAt(ball, c, now), mobileElapsedMs: 130 } : {}),
    settings: { strategy },
  });
}
const driving = (r: ScriptResult) => r.moves.filter((m) => m.move !== "h").length;
const endReachable = (g: GeneratedRoom) =>
  g.reachable.some((c) => c.col === g.cols - 1 && c.row === g.rows - 1);

const cases = [
  ...FURNISHED.flatMap((g) => [0, 250].map((ms) => ({ kind: "furnished", g, ms }))),
  ...WITH_BALL.flatMap((g) => [0, 250].map((ms) => ({ kind: "with a ball", g, ms }))),
];

/** Both strategies' runs of a case, made inside the first `it` that needs them (so `-t` picks a room). */
const runs = new Map<(typeof cases)[number], { ours: ScriptResult; seed: ScriptResult }>();
function runsOf(c: (typeof cases)[number]): { ours: ScriptResult; seed: ScriptResult } {
  let r = runs.get(c);
  if (!r) runs.set(c, (r = { ours: run(c.g, "default", c.ms), seed: run(c.g, "seed", c.ms) }));
  return r;
}

describe("generated rooms", () => {
  it.each(
    cases.map((c) => [`${c.g.name} (${c.g.cols}×${c.g.rows}, ${c.kind}), bumps ${c.ms} ms in`, c] as const),
  )("%s: every reachable tile cleaned, within the move budget, fewer moves than the seed", (_name, c) => {
    const { g } = c;
    const { ours, seed } = runsOf(c);
    expect(g.reachable.filter((c) => ours.visited[c.row]![c.col] !== "1")).toEqual([]);
    expect(g.reachable.filter((c) => ours.session.map.get(c) === "x")).toEqual([]);
    expect(ours.session.phase).toBe(endReachable(g) ? "done" : "stopped");
    // 2 moves per reachable tile, plus 4 per furniture tile (its bumps and the way round), plus 12 per
    // object (its rechecks, backing up)
    const furniture = g.world.join("").replace(/\./g, "").length;
    const objects = Object.keys(g.names).length + (g.ball ? 1 : 0);
    expect(driving(ours)).toBeLessThanOrEqual(2 * g.reachable.length + 4 * furniture + 12 * objects);
    expect(driving(ours)).toBeLessThan(driving(seed));
  });

  it.each(["furnished", "with a ball"])("%s: at most 0.6× the seed's moves in all", (kind) => {
    const mine = cases.filter((c) => c.kind === kind);
    const ours = mine.reduce((n, c) => n + driving(runsOf(c).ours), 0);
    const seed = mine.reduce((n, c) => n + driving(runsOf(c).seed), 0);
    expect(mine.length).toBeGreaterThan(40);
    expect(ours).toBeLessThanOrEqual(0.6 * seed);
  });
});

import { describe, expect, it } from "vitest";
import type { TourProgress } from "../../../../../../server/cleaner/planner/coverage/followTour.js";
import { defaultStrategy } from "../../../../../../server/cleaner/planner/strategies/default.js";
import type { GoalStrategy } from "../../../../../../server/cleaner/planner/strategies/GoalStrategy.js";
import { generateRoom } from "../../session/generatedRooms.js";
import { roomOf, runScripted } from "../../session/scriptedRobot.js";

/** The default strategy with `tour: "learnt"`, counting how each step it took stood to the tour. */
function counted(): { strategy: GoalStrategy; how: Map<TourProgress["how"], number> } {
  const inner = defaultStrategy({ tour: "learnt" });
  const how = new Map<TourProgress["how"], number>();
  let last: TourProgress | null | undefined = null;
  const strategy: GoalStrategy = {
    ...inner,
    next(input) {
      const out = inner.next(input);
      const tour = out.memory.tour;
      if (tour && tour !== last) how.set(tour.how, (how.get(tour.how) ?? 0) + 1);
      last = tour;
      return out;
    },
  };
  return { strategy, how };
}

/**
 * tour "learnt" (a first run follows a tour over the map learnt so far once most of the room is clean,
 * planned anew at each bump): on generated furnished rooms with hidden furniture, bumps on the tile border
 * and half a tile in, it still cleans every reachable tile, marks none of them x, ends the run, and needs
 * fewer moves than the 2018 seed.
 */
describe('tour "learnt" on first runs', () => {
  const rooms = Array.from({ length: 6 }, (_, i) => generateRoom(i + 1));
  it.each(
    rooms.flatMap((g) =>
      [0, 250].map((ms) => [`${g.name} (${g.cols}×${g.rows}), bumps ${ms} ms in`, g, ms] as const),
    ),
  )(
    "%s: every reachable tile, fewer moves than the seed, the tour followed and planned anew",
    (_name, g, ms) => {
      const { strategy, how } = counted();
      const room = roomOf(g.cols, g.rows);
      const ours = runScripted({ room, world: g.world, names: g.names, bumpElapsedMs: ms, strategy });
      const seed = runScripted({
        room,
        world: g.world,
        names: g.names,
        bumpElapsedMs: ms,
        settings: { strategy: "seed" },
      });
      expect(g.reachable.filter((c) => ours.visited[c.row]![c.col] !== "1")).toEqual([]);
      expect(g.reachable.filter((c) => ours.session.map.get(c) === "x")).toEqual([]);
      const endReachable = g.reachable.some((c) => c.col === g.cols - 1 && c.row === g.rows - 1);
      expect(ours.session.phase).toBe(endReachable ? "done" : "stopped");
      const driving = (r: typeof ours) => r.moves.filter((m) => m.move !== "h").length;
      expect(driving(ours)).toBeLessThan(driving(seed));
      expect(how.get("followed") ?? 0).toBeGreaterThan(0);
      expect(how.get("planned") ?? 0).toBeGreaterThan(0);
      expect(how.get("repaired") ?? 0).toBe(0);
    },
  );
});

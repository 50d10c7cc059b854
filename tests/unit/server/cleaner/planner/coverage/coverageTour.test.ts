import { describe, expect, it } from "vitest";
import { FACING_DELTA, type Cell, type Pose } from "../../../../../../shared/tiles.js";
import {
  planTour,
  repairTour,
  type CoverageTour,
} from "../../../../../../server/cleaner/planner/coverage/coverageTour.js";
import { coverageGrid } from "../../../../../../server/cleaner/planner/coverage/coverageGrid.js";
import { followTour, tourGoesAhead } from "../../../../../../server/cleaner/planner/coverage/followTour.js";
import { orientation, segmentsOf } from "../../../../../../server/cleaner/planner/coverage/segments.js";
import {
  endsOf,
  legTurns,
  orderCost,
  TourCosts,
} from "../../../../../../server/cleaner/planner/coverage/tourCosts.js";
import { greedyOrder, improveOrder } from "../../../../../../server/cleaner/planner/coverage/tourOrder.js";
import { lowerBound } from "../../../../../../server/cleaner/planner/lowerBound.js";
import { TileMap } from "../../../../../../server/cleaner/planner/TileMap.js";
import { seededRandom } from "../../../../../helpers/seededRandom.js";

/** Drive `tour` on `map` move by move: every move must stay on free tiles; returns the tiles entered. */
function drive(map: TileMap, tour: CoverageTour): { entered: Set<number>; last: Pose } {
  const entered = new Set<number>([map.index(tour.start)]);
  let pose = tour.start;
  tour.moves.forEach((m, k) => {
    const next = tour.poses[k] as Pose;
    if (m === "w" || m === "s") {
      const { dc, dr } = FACING_DELTA[pose.facing];
      const sign = m === "w" ? 1 : -1;
      expect({ col: next.col, row: next.row }).toEqual({
        col: pose.col + sign * dc,
        row: pose.row + sign * dr,
      });
      expect(map.isWalkable(next), `move ${k} drives onto (${next.col},${next.row})`).toBe(true);
      expect(map.get(next)).not.toBe("x");
      entered.add(map.index(next));
    } else expect({ col: next.col, row: next.row }).toEqual({ col: pose.col, row: pose.row });
    pose = next;
  });
  return { entered, last: pose };
}

function zeros(map: TileMap): number[] {
  const out: number[] = [];
  for (let i = 0; i < map.size; i++) if (map.cells[i] === "0") out.push(i);
  return out;
}

/** Seeded furnished rooms: random boxes of x, start (0,0) facing s, end at the bottom-right corner. */
function furnished(seed: number): { map: TileMap; start: Pose; end: Cell; tiles: string[] } {
  const rnd = seededRandom(seed);
  const cols = 5 + Math.floor(rnd() * 12);
  const rows = 5 + Math.floor(rnd() * 12);
  const grid = Array.from({ length: rows }, () => Array<string>(cols).fill("0"));
  for (let k = 0; k < (cols * rows) / 20; k++) {
    const c = Math.floor(rnd() * cols);
    const r = Math.floor(rnd() * rows);
    const w = 1 + Math.floor(rnd() * 3);
    const h = 1 + Math.floor(rnd() * 3);
    for (let y = r; y < Math.min(rows, r + h); y++)
      for (let x = c; x < Math.min(cols, c + w); x++)
        if (!((x < 2 && y < 2) || (x >= cols - 2 && y >= rows - 2))) (grid[y] as string[])[x] = "x";
  }
  const start: Pose = { col: 0, row: 0, facing: "s" };
  const map = TileMap.fromRows(grid.map((l) => l.join(""))).visit(start);
  const todo = coverageGrid(map, start);
  const tiles = map
    .toRows()
    .map((l, r) => [...l].map((ch, c) => (ch === "1" || todo.todo[r * cols + c] === 1 ? "1" : ".")).join(""));
  return { map, start, end: { col: cols - 1, row: rows - 1 }, tiles };
}

describe("planTour (the whole-route coverage planner)", () => {
  it("sweeps an empty room in lanes along its longer side, as few moves as the lower bound", () => {
    for (const [cols, rows] of [
      [6, 3],
      [3, 6],
      [7, 4],
    ] as const) {
      const start: Pose = { col: 0, row: 0, facing: cols >= rows ? "e" : "s" };
      // the boustrophedon ends on the last lane's far end when the lanes are odd, else on its near end
      const lanes = Math.min(cols, rows);
      const far = lanes % 2 === 1;
      const end =
        cols >= rows
          ? { col: far ? cols - 1 : 0, row: rows - 1 }
          : { col: cols - 1, row: far ? rows - 1 : 0 };
      const map = TileMap.empty(cols, rows).visit(start);
      const tour = planTour(map, start, end) as CoverageTour;
      const ones = Array.from({ length: rows }, () => "1".repeat(cols));
      expect(tour.moves.length).toBe(lowerBound({ tiles: ones, start, end }).moves);
      expect(tour.sweeps.every((s) => s.segment.vertical === cols < rows)).toBe(true);
      expect(drive(map, tour).entered.size).toBe(cols * rows);
    }
  });

  it("covers every reachable tile of 12 seeded furnished rooms, ends on the end tile, within 1.4× the bound", () => {
    const ratios: number[] = [];
    for (let seed = 1; seed <= 12; seed++) {
      const { map, start, end, tiles } = furnished(seed);
      const tour = planTour(map, start, end) as CoverageTour;
      const { entered, last } = drive(map, tour);
      const { todo } = coverageGrid(map, start);
      for (let i = 0; i < todo.length; i++)
        if (todo[i] === 1) expect(entered.has(i), `seed ${seed} tile ${i}`).toBe(true);
      if (tiles[end.row]?.[end.col] === "1") expect({ col: last.col, row: last.row }).toEqual(end);
      const bound = lowerBound({ tiles, start, end }).moves;
      expect(tour.moves.length).toBeGreaterThanOrEqual(bound);
      ratios.push(tour.moves.length / bound);
    }
    ratios.sort((a, b) => a - b);
    expect(ratios[ratios.length - 1]).toBeLessThanOrEqual(1.4);
    expect(ratios[ratios.length >> 1]).toBeLessThanOrEqual(1.25);
  });

  it("is the same plan every time (no clock, no randomness)", () => {
    const { map, start, end } = furnished(7);
    expect(planTour(map, start, end)).toEqual(planTour(map, start, end));
  });

  it("plans nothing when nothing is left to clean", () => {
    const start: Pose = { col: 0, row: 0, facing: "e" };
    expect(planTour(TileMap.fromRows(["1x", "xx"]), start, { col: 0, row: 0 })).toBeNull();
  });
});

describe("the sweep order", () => {
  it("counts the turns of one or two straight legs, driven forward or backward", () => {
    expect(legTurns(1, 3, 0, 1)).toBe(0); // east, 3 on, still east
    expect(legTurns(1, -3, 0, 1)).toBe(0); // backward 3, still east
    expect(legTurns(0, 1, 0, 2)).toBe(2); // the next lane of a boustrophedon: turn, (step), turn
    expect(legTurns(0, 0, 0, 2)).toBe(2); // turning round on the spot
    expect(legTurns(0, 2, 3, -1)).toBe(1); // north: the rows leg first, backward, then one turn for the other
  });

  it("2-opt and or-opt never make an order dearer, and undo a scrambled order of lanes", () => {
    const map = TileMap.empty(8, 5).visit({ col: 0, row: 0 });
    const start: Pose = { col: 0, row: 0, facing: "s" };
    const grid = coverageGrid(map, start);
    const segments = segmentsOf(grid, orientation(grid, "col"));
    const costs = new TourCosts(grid, endsOf(grid, segments), start, { col: 7, row: 4 });
    // the column lanes in a scrambled order, every other one the wrong way round
    const scrambled = [6, 1, 4, 7, 0, 3, 5, 2].map((k, i) => 2 * k + (i % 2));
    const better = improveOrder(costs, scrambled, 1_000_000);
    expect(orderCost(costs, better)).toBeLessThan(orderCost(costs, scrambled));
    expect(orderCost(costs, better)).toBeLessThanOrEqual(orderCost(costs, greedyOrder(costs)));
    // as cheap as the boustrophedon (lanes 0..7 left to right, down, up, down, ...), the best there is here
    const boustrophedon = [0, 3, 4, 7, 8, 11, 12, 15];
    expect(orderCost(costs, better)).toBe(orderCost(costs, boustrophedon));
    expect(new Set(better.map((id) => id >> 1)).size).toBe(8);
    expect(orderCost(costs, improveOrder(costs, better, 1_000_000))).toBe(orderCost(costs, better));
  });
});

describe("repairTour and followTour (an obstacle learnt on the way)", () => {
  it("keeps the order of the sweeps not done and routes round the new obstacle", () => {
    const start: Pose = { col: 0, row: 0, facing: "s" };
    const map = TileMap.empty(6, 6).visit(start);
    const tour = planTour(map, start, { col: 5, row: 5 }) as CoverageTour;
    const at = (tour.sweeps[1] as { doneAt: number }).doneAt;
    const pose = tour.poses[at - 1] as Pose;
    let learnt = map;
    for (let k = 0; k < at; k++) learnt = learnt.visit(tour.poses[k] as Pose);
    // furniture in the middle of what is left
    learnt = learnt.confirm({ col: 3, row: 2 }).confirm({ col: 3, row: 3 });
    const mended = repairTour(tour, at, learnt, pose, { col: 5, row: 5 }) as CoverageTour;
    // the repair searches in the plan's memory (no new arrays of tiles × headings per repair)
    expect(mended.scratch).toBe(tour.scratch);
    // a repair drives the next few sweeps; reaching their end drives the next few (the same repair)
    let part: CoverageTour | null = mended;
    let map2 = learnt;
    const entered = new Set<number>();
    let last = pose;
    for (let k = 0; part !== null && k < 20; k++) {
      const driven = drive(map2, part);
      for (const i of driven.entered) entered.add(i);
      for (const p of part.poses) map2 = map2.visit(p);
      last = driven.last;
      part =
        part.queued.length > 0 ? repairTour(part, part.moves.length, map2, last, { col: 5, row: 5 }) : null;
    }
    for (const i of zeros(learnt)) expect(entered.has(i)).toBe(true);
    expect({ col: last.col, row: last.row }).toEqual({ col: 5, row: 5 });
    // the next sweep is the one the tour had next
    const planned = tour.sweeps[2]?.segment;
    expect(mended.sweeps[0]?.segment.lane).toBe(planned?.lane);
    expect(mended.sweeps[0]?.segment.vertical).toBe(planned?.vertical);
  });

  it("follows while the robot is where the tour says, repairs when the way ahead is blocked", () => {
    const start: Pose = { col: 0, row: 0, facing: "s" };
    const end = { col: 4, row: 4 };
    const map = TileMap.fromRows(["00000", "00000", "00x00", "00000", "00000"]).visit(start);
    const first = followTour(null, map, start, end, {});
    expect(first?.progress.how).toBe("planned");
    const pose = first?.leg.path.poses[0] as Pose;
    const second = followTour(first?.progress, map.visit(pose), pose, end, {});
    expect(second?.progress.how).toBe("followed");
    expect(second?.progress.at).toBe(2);
    // the tile the tour drives onto next is found blocked: the robot stays, the tour is repaired
    const tour = second?.progress.tour as CoverageTour;
    const blockedAt = tour.moves.findIndex((m, k) => k >= 1 && m === "w");
    const blocked = tour.poses[blockedAt] as Pose;
    const here = tour.poses[blockedAt - 1] as Pose;
    let seen = map;
    for (let k = 0; k < blockedAt; k++) seen = seen.visit(tour.poses[k] as Pose);
    seen = seen.confirm(blocked);
    const third = followTour({ tour, at: blockedAt, how: "followed" }, seen, here, end, {});
    expect(third?.progress.how).toBe("repaired");
    expect(third?.leg.path.poses.some((p) => p.col === blocked.col && p.row === blocked.row)).toBe(false);
  });

  it("picks the tour up a move back (the last move bumped) or a move on (another rule drove it)", () => {
    const start: Pose = { col: 0, row: 0, facing: "s" };
    const end = { col: 4, row: 4 };
    const map = TileMap.empty(5, 5).visit(start);
    const first = followTour(null, map, start, end, {});
    const tour = first?.progress.tour as CoverageTour;
    const k = tour.moves.findIndex((m, i) => i >= 2 && m === "w" && tour.moves[i + 1] === "w");
    const before = tour.poses[k - 1] as Pose;
    let seen = map;
    for (let i = 0; i < k; i++) seen = seen.visit(tour.poses[i] as Pose);
    // the session sent move k and asked again: the robot is still where it was (a bump stopped it)
    const bumped = followTour({ tour, at: k + 1, how: "followed" }, seen, before, end, {});
    expect(bumped?.progress).toMatchObject({ how: "followed", at: k + 1 });
    expect(bumped?.leg.path.moves[0]).toBe("w");
    expect(tourGoesAhead({ tour, at: k + 1, how: "followed" }, before)).toBe(true);
    // move k was driven by another rule (a recheck straight ahead) before the tour was asked
    const on = tour.poses[k] as Pose;
    const driven = followTour({ tour, at: k, how: "followed" }, seen.visit(on), on, end, {});
    expect(driven?.progress).toMatchObject({ how: "followed", at: k + 2 });
    // two moves off is off the tour: repaired
    const far = followTour({ tour, at: k + 2, how: "followed" }, seen, before, end, {});
    expect(far?.progress.how).toBe("repaired");
  });
});

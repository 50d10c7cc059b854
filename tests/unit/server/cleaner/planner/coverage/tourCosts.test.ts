import { describe, expect, it } from "vitest";
import type { Pose } from "../../../../../../shared/tiles.js";
import { coverageGrid } from "../../../../../../server/cleaner/planner/coverage/coverageGrid.js";
import { FloodCache } from "../../../../../../server/cleaner/planner/coverage/FloodCache.js";
import { orientation, segmentsOf } from "../../../../../../server/cleaner/planner/coverage/segments.js";
import { endsOf, orderCost, TourCosts } from "../../../../../../server/cleaner/planner/coverage/tourCosts.js";
import { greedyOrder, improveOrder } from "../../../../../../server/cleaner/planner/coverage/tourOrder.js";
import { TileMap } from "../../../../../../server/cleaner/planner/TileMap.js";
import { seededRandom } from "../../../../../helpers/seededRandom.js";

/** Tile distances by a plain breadth-first search (the reference the cache is checked against). */
function distances(free: Uint8Array, cols: number, from: number): number[] {
  const dist = Array<number>(free.length).fill(-1);
  dist[from] = 0;
  const queue = [from];
  for (let h = 0; h < queue.length; h++) {
    const i = queue[h] as number;
    const c = i % cols;
    for (const j of [c > 0 ? i - 1 : -1, c < cols - 1 ? i + 1 : -1, i - cols, i + cols])
      if (j >= 0 && j < free.length && free[j] === 1 && dist[j] === -1) {
        dist[j] = (dist[i] as number) + 1;
        queue.push(j);
      }
  }
  return dist;
}

function furnishedGrid(seed: number, cols: number, rows: number) {
  const rnd = seededRandom(seed);
  const lines = Array.from({ length: rows }, (_, r) =>
    Array.from({ length: cols }, (_, c) => (r + c > 1 && rnd() < 0.18 ? "x" : "0")).join(""),
  );
  const start: Pose = { col: 0, row: 0, facing: "s" };
  const map = TileMap.fromRows(lines).visit(start);
  return { grid: coverageGrid(map, start), start };
}

describe("FloodCache (tile distances out to a radius)", () => {
  it("has the full flood's distance for every tile within the radius, nearest first, and no other", () => {
    const { grid } = furnishedGrid(3, 24, 18);
    const cache = new FloodCache(grid, 6);
    for (const from of [0, 30, 200, 431]) {
      if (grid.free[from] !== 1) continue;
      const full = distances(grid.free, grid.cols, from);
      const f = cache.get(from);
      const seen = new Map<number, number>();
      for (let k = 0; k < f.tiles.length; k++) {
        if (k > 0) expect(f.dist[k]).toBeGreaterThanOrEqual(f.dist[k - 1] as number);
        seen.set(f.tiles[k] as number, f.dist[k] as number);
      }
      for (let i = 0; i < full.length; i++) {
        const d = full[i] as number;
        if (d >= 0 && d <= 6) expect(seen.get(i), `tile ${i}`).toBe(d);
        else expect(seen.has(i)).toBe(false);
      }
      expect(cache.get(from)).toBe(f);
    }
  });
});

describe("TourCosts (the estimate the order search works on)", () => {
  it("is symmetric under reversal and keeps each sweep's cheapest successors within reach, cheapest first", () => {
    for (let seed = 1; seed <= 6; seed++) {
      const { grid, start } = furnishedGrid(seed, 14, 11);
      const segments = segmentsOf(grid, orientation(grid, "cut-col"));
      const end = { col: 13, row: 10 };
      const ends = endsOf(grid, segments);
      const costs = new TourCosts(grid, ends, start, end, new FloodCache(grid, 8));
      const m = costs.size;
      for (let a = 0; a < m; a++)
        for (let b = 0; b < m; b++) expect(costs.at(a, b), `${a} → ${b}`).toBe(costs.at(b ^ 1, a ^ 1));
      for (let a = 0; a <= m; a++) {
        const list = Array.from(costs.list.subarray(costs.first[a], costs.first[a + 1]));
        expect(list.length).toBeLessThanOrEqual(8);
        const prices = list.map((b) => costs.at(a, b));
        expect(prices).toEqual([...prices].sort((x, y) => x - y));
        // nothing within the flood's reach left out is cheaper than the dearest kept (other segments only)
        const from = a === m ? start.row * grid.cols + start.col : (ends.exit[a] as number);
        const dist = distances(grid.free, grid.cols, from);
        if (list.length === 8)
          for (let b = 0; b < m; b++)
            if ((a === m || b >> 1 !== a >> 1) && (dist[ends.entry[b] as number] as number) <= 8)
              if (!list.includes(b)) expect(costs.at(a, b)).toBeGreaterThanOrEqual(prices[7] as number);
      }
    }
  });

  it("the iterated local search is deterministic and never dearer than nearest neighbour", () => {
    const { grid, start } = furnishedGrid(9, 20, 16);
    const segments = segmentsOf(grid, orientation(grid, "row"));
    const costs = new TourCosts(
      grid,
      endsOf(grid, segments),
      start,
      { col: 19, row: 15 },
      new FloodCache(grid, 10),
    );
    const greedy = greedyOrder(costs);
    const a = improveOrder(costs, greedy, 30_000);
    expect(improveOrder(costs, greedy, 30_000)).toEqual(a);
    expect(orderCost(costs, a)).toBeLessThanOrEqual(orderCost(costs, greedy));
    expect([...a.map((id) => id >> 1)].sort((x, y) => x - y)).toEqual(segments.map((_, k) => k));
    // more budget: never dearer
    expect(orderCost(costs, improveOrder(costs, greedy, 120_000))).toBeLessThanOrEqual(orderCost(costs, a));
  });
});

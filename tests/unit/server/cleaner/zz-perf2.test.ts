import { test } from "vitest";
import { TileMap } from "/work/main/server/cleaner/planner/TileMap.js";
import { nearest } from "/work/main/server/cleaner/planner/nearest.js";
import { plan } from "/work/main/server/cleaner/planner/astar.js";
import { reachable } from "/work/main/server/cleaner/planner/reachable.js";
test("perf2", () => {
  const n = 200;
  const rows = Array.from({ length: n }, (_, r) => Array.from({ length: n }, (_, c) => (r % 10 === 5 && c % 20 !== 3 ? "x" : "1")).join(""));
  rows[n - 1] = rows[n - 1]!.slice(0, n - 1) + "0";
  const map = TileMap.fromRows(rows);
  const from = { col: 0, row: 0, facing: "s" as const };
  for (let k = 0; k < 30; k++) {
    let t = performance.now(); const p = nearest(map, from, (i, g) => (map.cells.charCodeAt(i) === 48 ? g : Infinity)); const tn = performance.now() - t;
    t = performance.now(); const q = plan(map, from, { col: n - 1, row: n - 1 }); const ta = performance.now() - t;
    t = performance.now(); reachable(map, from); const tr = performance.now() - t;
    t = performance.now(); map.visit({ col: 5, row: 0 }).cells.charCodeAt(100); const tv = performance.now() - t;
    console.log("nearest", tn.toFixed(2), p?.cost, "astar", ta.toFixed(2), q?.cost, "flood", tr.toFixed(2), "visit", tv.toFixed(3));
  }
});

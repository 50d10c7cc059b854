import type { Scene } from "../../shared/scene.js";
import { BlockedTiles } from "../../sim/BlockedTiles.js";

/** What the room really is, from the scene geometry: which tiles a robot could ever clean. */
export interface ReachableTiles {
  /** one string per row, `1` where a tile is free and reachable from the robot's starting tile */
  rows: string[];
  count: number;
}

/**
 * The free tiles reachable from the robot's starting tile by steps n/e/s/w in the real scene, on the sim's
 * own geometry: a tile where the robot would overlap a permanent static obstacle is not free
 * (BlockedTiles.permanentIn).
 */
export function reachableTiles(scene: Scene): ReachableTiles {
  const { cols, rows } = scene.room;
  const reach = BlockedTiles.permanentIn(scene).reachableFrom(scene.robot);
  const out: string[] = [];
  for (let r = 0; r < rows; r++) {
    let line = "";
    for (let c = 0; c < cols; c++) line += reach.has(`${c},${r}`) ? "1" : "0";
    out.push(line);
  }
  return { rows: out, count: reach.size };
}

/** How many of the `reachable` tiles the `visited` grid (rows of 0/1) has a `1` on. */
export function countCleaned(reachable: readonly string[], visited: readonly string[]): number {
  let n = 0;
  reachable.forEach((row, r) => {
    for (let c = 0; c < row.length; c++) if (row[c] === "1" && visited[r]?.[c] === "1") n++;
  });
  return n;
}

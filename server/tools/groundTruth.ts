import type { Scene } from "../../shared/scene.js";
import { BlockedTiles } from "../../sim/legacy/legacyGeometry.js";

/** What the room really is, from the scene geometry: which tiles a robot could ever clean. */
export interface ReachableTiles {
  /** one string per row, `1` where a tile is free and reachable from the robot's starting tile */
  rows: string[];
  count: number;
}

/**
 * The free tiles reachable from the robot's starting tile by steps n/e/s/w in the real scene. A tile that
 * a permanent static obstacle touches is not free (the sim's own overlap rule). Moving obstacles and static
 * ones with an `activeMs` window do not block: they go away, and the floor under them must be cleaned.
 */
export function reachableTiles(scene: Scene): ReachableTiles {
  const { cols, rows } = scene.room;
  const permanent = scene.staticObstacles.filter((o) => !o.activeMs);
  const reach = new BlockedTiles(cols, rows, permanent).reachableFrom(scene.robot);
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

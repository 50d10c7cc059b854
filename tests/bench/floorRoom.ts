import type { Scene } from "../../shared/scene.js";
import type { Cell } from "../../shared/tiles.js";
import type { FloorRoom } from "../../server/cleaner/planner/firstRunFloor.js";
import { reachableTiles } from "../../server/tools/groundTruth.js";
import { BlockedTiles } from "../../sim/BlockedTiles.js";

/**
 * The room the first-run floor judges a scene by: its reachable tiles, pose and end-point, and the tiles each
 * permanent static object blocks on the sim's own geometry (BlockedTiles: a robot on the tile would overlap
 * it). Moving and timed objects are left out: the floor is only claimed for scenes without them.
 */
export function floorRoom(scene: Scene): FloorRoom {
  const { cols, rows } = scene.room;
  const objects = scene.staticObstacles
    .filter((o) => !o.activeMs)
    .map((o) => {
      const blocked = new BlockedTiles(cols, rows, [o]);
      const tiles: Cell[] = [];
      for (let row = Math.max(0, Math.floor(o.y)); row < Math.min(rows, Math.ceil(o.y + o.h) + 1); row++)
        for (let col = Math.max(0, Math.floor(o.x)); col < Math.min(cols, Math.ceil(o.x + o.w) + 1); col++)
          if (blocked.has({ col, row })) tiles.push({ col, row });
      return tiles;
    });
  return { tiles: reachableTiles(scene).rows, start: scene.robot, end: scene.end, objects };
}

import {
  FACING_DELTA,
  FACINGS,
  turnLeft,
  turnRight,
  type Cell,
  type Pose,
} from "../../../../../shared/tiles.js";
import type { DriveMove, MoveCosts, Path } from "../../../../../server/cleaner/planner/Path.js";
import type { TileMap } from "../../../../../server/cleaner/planner/TileMap.js";

/**
 * A deliberately naive reference planner for the tests: Dijkstra over every (tile, heading) state with a
 * linear scan for the minimum, written independently of the production search.
 */
export function bruteForceCost(
  map: TileMap,
  from: Pose,
  isGoal: (c: Cell) => boolean,
  costs: MoveCosts = { forward: 1, turn: 1 },
): number | null {
  const key = (p: Pose) => `${p.col},${p.row},${p.facing}`;
  const dist = new Map<string, number>([[key(from), 0]]);
  const open = new Map<string, Pose>([[key(from), from]]);
  const done = new Set<string>();
  while (open.size > 0) {
    let best: Pose | null = null;
    for (const p of open.values()) if (best === null || dist.get(key(p))! < dist.get(key(best))!) best = p;
    const p = best!;
    const d = dist.get(key(p))!;
    open.delete(key(p));
    done.add(key(p));
    if (isGoal(p)) return d;
    const { dc, dr } = FACING_DELTA[p.facing];
    const ahead = { col: p.col + dc, row: p.row + dr };
    const next: Array<[Pose, number]> = [
      [{ ...p, facing: turnLeft(p.facing) }, costs.turn],
      [{ ...p, facing: turnRight(p.facing) }, costs.turn],
    ];
    if (map.isWalkable(ahead))
      next.push([{ ...p, ...ahead }, costs.forward + (map.get(ahead) === "p" ? (costs.suspect ?? 0) : 0)]);
    // backward (when it has a cost): onto a cleaned tile, or onto a 0 when backwardUnknown is set
    const behind = { col: p.col - dc, row: p.row - dr };
    const back = map.contains(behind) ? map.get(behind) : null;
    if (costs.backward !== undefined && back === "1") next.push([{ ...p, ...behind }, costs.backward]);
    if (costs.backward !== undefined && costs.backwardUnknown !== undefined && back === "0")
      next.push([{ ...p, ...behind }, costs.backward + costs.backwardUnknown]);
    for (const [q, c] of next) {
      if (done.has(key(q))) continue;
      if (!dist.has(key(q)) || d + c < dist.get(key(q))!) {
        dist.set(key(q), d + c);
        open.set(key(q), q);
      }
    }
  }
  return null;
}

/** Replays a path's moves: every pose follows from the one before, every forward move enters a walkable tile. */
export function replay(
  map: TileMap,
  from: Pose,
  path: Path,
  costs: MoveCosts = { forward: 1, turn: 1 },
): number {
  let p = from;
  let cost = 0;
  path.moves.forEach((m: DriveMove, i) => {
    if (m === "w") {
      const { dc, dr } = FACING_DELTA[p.facing];
      p = { ...p, col: p.col + dc, row: p.row + dr };
      if (!map.isWalkable(p)) throw new Error(`move ${i} enters (${p.col},${p.row}), which is not walkable`);
      cost += costs.forward + (map.get(p) === "p" ? (costs.suspect ?? 0) : 0);
    } else if (m === "s") {
      const { dc, dr } = FACING_DELTA[p.facing];
      p = { ...p, col: p.col - dc, row: p.row - dr };
      const state = map.isWalkable(p) ? map.get(p) : null;
      if (state !== "1" && !(state === "0" && costs.backwardUnknown !== undefined))
        throw new Error(`move ${i} backs onto (${p.col},${p.row}), which is not free`);
      if (costs.backward === undefined) throw new Error(`move ${i} goes backward with no backward cost`);
      cost += costs.backward + (state === "0" ? (costs.backwardUnknown ?? 0) : 0);
    } else {
      p = { ...p, facing: m === "a" ? turnLeft(p.facing) : turnRight(p.facing) };
      cost += costs.turn;
    }
    const pose = path.poses[i];
    if (!pose || pose.col !== p.col || pose.row !== p.row || pose.facing !== p.facing)
      throw new Error(`pose ${i} is ${JSON.stringify(pose)}, the moves give ${JSON.stringify(p)}`);
  });
  return cost;
}

export const ALL_FACINGS = FACINGS;

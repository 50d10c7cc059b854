import type { Cell, Pose } from "../../../shared/tiles.js";
import { posesAlong, type DriveMove, type Path } from "./Path.js";
import { SearchScratch, type Scratch2018 } from "./SearchScratch.js";
import { facingIndex } from "./StateSearch.js";
import { isWalkableCode, type TileMap } from "./TileMap.js";

/** Facing index i is FACINGS[i] (n e s w): left is +3, right is +1 (mod 4). */
const DC = [0, 1, 0, -1] as const;
const DR = [-1, 0, 1, 0] as const;
const MOVE_OF: readonly DriveMove[] = ["w", "a", "d"];

/**
 * The 2018 A* (report §4, astar.pl's findMove/4), reproduced move for move so that the seed strategy plans
 * the paths 2018 planned, not merely paths as short. It is not an optimal A*; what makes it 2018's:
 * - cost 1 per move, heuristic the Manhattan distance of the tile (the heading is ignored), f = g + h;
 * - successors in next/2's order: forward (only onto a walkable tile inside the room), then turn left, then
 *   turn right;
 * - filterVisited/4: a state is marked visited when it is generated, not when it is expanded, and a forward
 *   move is dropped when any state of its tile was visited, whatever the heading (a turn only when its
 *   exact state was);
 * - sort/3 orders one expansion's successors by heuristic, equal ones in reverse of next/2's order;
 * - mergeSorted/4 puts new paths before old ones of equal f, so the open list is ordered by f, then by
 *   expansion, newest first, then by that sort. A heap keyed that way pops what the list had first;
 * - the goal test is on the first open path: its tile is the goal, in any heading.
 * Null when the goal cannot be reached (2018's findMove failed, and establishGoal/1 backtracked).
 * `scratch`: the caller's reusable search memory (a fresh one when not given).
 */
export function plan2018(
  map: TileMap,
  from: Pose,
  goal: Cell,
  scratch: SearchScratch = new SearchScratch(),
): Path | null {
  if (!map.contains(goal)) return null;
  const s = scratch.take2018(map.size);
  try {
    return search2018(map, from, goal, s);
  } finally {
    scratch.giveBack2018(s);
  }
}

function search2018(map: TileMap, from: Pose, goal: Cell, s: Scratch2018): Path | null {
  const { cols, rows, cells } = map;
  const { parent, via, depth, state, tile, gen, heap } = s;
  const goalIndex = map.index(goal);
  const h = (t: number): number => Math.abs((t % cols) - goal.col) + Math.abs(((t / cols) | 0) - goal.row);
  const start = map.index(from) * 4 + facingIndex(from.facing);
  heap.clear();
  state[start] = gen;
  tile[start >> 2] = gen;
  parent[start] = -1;
  depth[start] = 0;
  heap.push(start, h(start >> 2), 0);
  let expansion = 0;
  const succ = [0, 0, 0];
  const kind = [0, 0, 0];
  const order = [0, 1, 2];
  while (heap.size > 0) {
    const cur = heap.pop();
    const t = cur >> 2;
    if (t === goalIndex) return pathTo(s, cur, from);
    const f = cur & 3;
    const g = (depth[cur] as number) + 1;
    expansion++;
    let n = 0;
    const col = (t % cols) + (DC[f] as number);
    const row = ((t / cols) | 0) + (DR[f] as number);
    if (col >= 0 && row >= 0 && col < cols && row < rows) {
      const ahead = row * cols + col;
      if (isWalkableCode(cells.charCodeAt(ahead)) && tile[ahead] !== gen) {
        succ[n] = ahead * 4 + f;
        kind[n++] = 0;
      }
    }
    const left = t * 4 + ((f + 3) & 3);
    if (state[left] !== gen) {
      succ[n] = left;
      kind[n++] = 1;
    }
    const right = t * 4 + ((f + 1) & 3);
    if (state[right] !== gen) {
      succ[n] = right;
      kind[n++] = 2;
    }
    // sort/3: by heuristic, ties in reverse of generation order (insertSort puts an equal one first)
    for (let i = 0; i < n; i++) order[i] = i;
    for (let i = 1; i < n; i++)
      for (let j = i; j > 0; j--) {
        const a = order[j - 1] as number;
        const b = order[j] as number;
        const ha = h((succ[a] as number) >> 2);
        const hb = h((succ[b] as number) >> 2);
        if (hb < ha || (hb === ha && b > a)) {
          order[j - 1] = b;
          order[j] = a;
        } else break;
      }
    for (let r = 0; r < n; r++) {
      const i = order[r] as number;
      const next = succ[i] as number;
      state[next] = gen;
      tile[next >> 2] = gen;
      parent[next] = cur;
      via[next] = kind[i] as number;
      depth[next] = g;
      heap.push(next, g + h(next >> 2), -expansion * 4 + r);
    }
  }
  return null;
}

function pathTo(s: Scratch2018, goalState: number, from: Pose): Path {
  const moves: DriveMove[] = [];
  for (let st = goalState; (s.parent[st] as number) >= 0; st = s.parent[st] as number)
    moves.push(MOVE_OF[s.via[st] as number] as DriveMove);
  moves.reverse();
  return { moves, poses: posesAlong(from, moves), cost: moves.length };
}

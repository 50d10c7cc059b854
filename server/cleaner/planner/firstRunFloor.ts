import { FACING_DELTA, type Cell } from "../../../shared/tiles.js";
import { laneMatching, type LaneCondition } from "./laneMatching.js";
import {
  lowerBound,
  stuckAtStart,
  tileGrid,
  type CoverageRoom,
  type LowerBound,
  type TileGrid,
} from "./lowerBound.js";

/** A room as the first-run floor sees it: the bound's room and the tiles each object blocks. */
export interface FloorRoom extends CoverageRoom {
  /**
   * One entry per permanent object (its name is its own: scene names are unique), the tiles of the grid it
   * blocks, in any order; tiles off the grid are ignored. Every tile next to a tile to clean that is not
   * one must be blocked by one of them.
   */
  readonly objects: readonly (readonly Cell[])[];
}

/** The first-run floor and what it is made of (docs/performance.md, "The first-run floor", proves each). */
export interface FirstRunFloor {
  /** moves no first run (no map) can beat: the bound's translations + turns + failed moves */
  readonly moves: number;
  /** the bound of the same room with its map known (lowerBound) */
  readonly bound: LowerBound;
  /** blocked tiles next to a tile to clean (∂R) */
  readonly edge: number;
  /** failed moves at least: the tiles of ∂R a run must try to be sure of the rest */
  readonly bumps: number;
  /** tiles of ∂R that every sure run tries (each alone meets one of its object's reaches) */
  readonly forced: number;
  /** 90° turns: the bound's, or more when lanes must point at the tiles of the reaches */
  readonly turns: number;
  /** the fewest lanes that cover every tile and point at a tile of every reach the matching can take in */
  readonly laneCover: number;
  /** the most reaches of one axis whose lanes are disjoint: each asks for a phase of its own */
  readonly forcedLanes: number;
}

/**
 * A lower bound on the moves of any first run that is sure to clean every reachable tile: it knows the
 * room's size but no furniture, and learns a tile is blocked only by moving into it (a failed move, one
 * published move at least), hearing the name of the object it hit. Names are unique, so a run may fill in
 * what lies between two bumps of one object; but every tile of ∂R must lie in the box spanned by the tiles
 * where one of the objects blocking it was tried (else a shrunk copy of each leaves it free and the run
 * sees no difference). So each object with own tiles (blocked by it alone) needs tried tiles that reach
 * as far left, right, up and down as those: the fewest that do are failed moves, and the lanes the run
 * drives must point at a tile of every reach. Pure; docs/performance.md, "The first-run floor", proves it.
 */
export function firstRunFloor(room: FloorRoom): FirstRunFloor {
  const grid = tileGrid(room.tiles);
  const { cols, rows } = grid;
  const edge = edgeTiles(grid);
  // blockers[i]: the objects blocking edge tile i; an object's edge tiles
  const blockers = new Map<number, number[]>(edge.map((i) => [i, []]));
  const tilesOf = room.objects.map((tiles, k) => {
    const own = new Set<number>();
    for (const { col, row } of tiles) {
      if (col < 0 || row < 0 || col >= cols || row >= rows) continue;
      const i = row * cols + col;
      const list = blockers.get(i);
      if (list === undefined || own.has(i)) continue;
      own.add(i);
      list.push(k);
    }
    return [...own];
  });
  for (const [i, list] of blockers)
    if (list.length === 0)
      throw new RangeError(
        `tile (${i % cols},${Math.floor(i / cols)}) is next to a tile to clean but no object blocks it`,
      );
  const isOwn = (i: number): boolean => blockers.get(i)?.length === 1;
  // objects that share a tile of ∂R form a group: a tried tile may count for several objects of a group,
  // never for two groups, so the groups' least tries add up
  const group = tilesOf.map((_, k) => k);
  const root = (k: number): number => (group[k] === k ? k : (group[k] = root(group[k] as number)));
  for (const [first, ...more] of blockers.values())
    for (const k of more) group[root(k)] = root(first as number);
  const members = new Map<number, number[]>();
  tilesOf.forEach((_, k) => members.set(root(k), [...(members.get(root(k)) ?? []), k]));
  const reaches: number[][] = [];
  let bumps = 0;
  for (const ks of members.values()) {
    const need = groupNeed(
      ks.map((k) => tilesOf[k] as number[]),
      cols,
      isOwn,
    );
    bumps += need.tries;
    reaches.push(...need.reaches);
  }
  return floorWith(room, grid, edge.length, bumps, reaches);
}

/**
 * The floor for runs that draw nothing from object names (docs/performance.md, "A name-blind run"): such a
 * run must try every tile of ∂R, so every one is forced and each costs a failed move.
 */
export function nameBlindFloor(room: CoverageRoom): FirstRunFloor {
  const grid = tileGrid(room.tiles);
  const edge = edgeTiles(grid);
  return floorWith(
    room,
    grid,
    edge.length,
    edge.length,
    edge.map((i) => [i]),
  );
}

/** The tiles of the grid (as r * cols + c) that are not to clean but next to one: ∂R. */
function edgeTiles({ cols, rows, at }: TileGrid): number[] {
  const out: number[] = [];
  for (let r = 0; r < rows; r++)
    for (let c = 0; c < cols; c++)
      if (!at(c, r) && (at(c - 1, r) || at(c + 1, r) || at(c, r - 1) || at(c, r + 1))) out.push(r * cols + c);
  return out;
}

/** Requirements per group at most, for the exact count (a bit each); bigger groups get a weaker count. */
const MOST_REACHES = 24;
/** Tiles of ∂R at most in a group of several objects for the search over every set of tried tiles. */
const EXACT_TILES = 12;

/**
 * What a group of objects (their tiles of ∂R) asks of every sure run. An object's own tiles (of ∂R, blocked
 * by it alone) must lie in the box spanned by its tried tiles, so these must reach as far left, right, up
 * and down as its own tiles do: four reaches per object with own tiles, each met by some of its ∂R tiles.
 * The fewest tiles that meet every reach (exact over the distinct sets of reaches a tile meets), and the
 * reaches (each the tiles that meet it).
 */
function groupNeed(
  objects: readonly (readonly number[])[],
  cols: number,
  isOwn: (i: number) => boolean,
): { tries: number; reaches: number[][] } {
  const colOf = (i: number) => i % cols;
  const rowOf = (i: number) => Math.floor(i / cols);
  // every reach: the tiles of its object that meet it
  const reaches: number[][] = [];
  let most = 0;
  for (const tiles of objects) {
    const own = tiles.filter(isOwn);
    if (own.length === 0) continue;
    const left = Math.min(...own.map(colOf));
    const right = Math.max(...own.map(colOf));
    const top = Math.min(...own.map(rowOf));
    const bottom = Math.max(...own.map(rowOf));
    const mine = [
      tiles.filter((i) => colOf(i) <= left),
      tiles.filter((i) => colOf(i) >= right),
      tiles.filter((i) => rowOf(i) <= top),
      tiles.filter((i) => rowOf(i) >= bottom),
    ];
    reaches.push(...mine);
    most = Math.max(most, fewest(mine));
  }
  const forced = new Set(reaches.flatMap((meeting) => (meeting.length === 1 ? meeting : [])));
  const all = [...new Set(objects.flat())];
  // several objects on few tiles: step 1's condition itself, over every set of tried tiles (it sees the
  // tiles that only shared objects block too); a tile is forced when all the others are not enough
  if (objects.length > 1 && all.length <= EXACT_TILES) {
    const enough = (tried: ReadonlySet<number>): boolean =>
      all.every((t) =>
        objects.some(
          (o) =>
            o.includes(t) &&
            spans(
              o.filter((i) => tried.has(i)),
              t,
              cols,
            ),
        ),
      );
    let tries = Infinity;
    for (let pick = 0; pick < 1 << all.length; pick++) {
      const tried = new Set(all.filter((_, j) => (pick & (1 << j)) !== 0));
      if (tried.size < tries && enough(tried)) tries = tried.size;
    }
    const more = all.filter((t) => !enough(new Set(all.filter((i) => i !== t)))).map((t) => [t]);
    return { tries, reaches: [...reaches, ...more] };
  }
  if (reaches.length === 0) return { tries: 0, reaches };
  // a big group: what its neediest object needs alone, and its forced tiles
  if (reaches.length > MOST_REACHES) return { tries: Math.max(most, forced.size), reaches };
  return { tries: fewest(reaches), reaches };
}

/** Whether tile t lies in the box the tiles `tried` span (between their extreme columns and rows). */
function spans(tried: readonly number[], t: number, cols: number): boolean {
  const c = t % cols;
  const r = Math.floor(t / cols);
  return (
    tried.some((i) => i % cols <= c) &&
    tried.some((i) => i % cols >= c) &&
    tried.some((i) => Math.floor(i / cols) <= r) &&
    tried.some((i) => Math.floor(i / cols) >= r)
  );
}

/** The fewest tiles that meet every one of `reaches` (each a list of the tiles that meet it; ≤ 31). */
function fewest(reaches: readonly (readonly number[])[]): number {
  const meets = new Map<number, number>();
  reaches.forEach((tiles, bit) => {
    for (const i of tiles) meets.set(i, (meets.get(i) ?? 0) | (1 << bit));
  });
  const kinds = [...new Set(meets.values())];
  const all = 2 ** reaches.length - 1;
  // breadth-first over the unions of k kinds: the first k whose unions hold every reach
  let level = new Set<number>([0]);
  for (let k = 1; k <= reaches.length; k++) {
    const next = new Set<number>();
    for (const u of level) for (const m of kinds) next.add(u | m);
    if (next.has(all)) return k;
    level = next;
  }
  throw new RangeError("some reach is met by no tile");
}

/**
 * The floor of a room whose ∂R needs `bumps` failed moves, and where every sure run tries a tile of each of
 * `reaches` (a reach of one tile is a forced tile).
 */
function floorWith(
  room: CoverageRoom,
  grid: TileGrid,
  edge: number,
  bumps: number,
  reaches: readonly (readonly number[])[],
): FirstRunFloor {
  const bound = lowerBound(room);
  const { cols, free, at } = grid;
  const { start } = room;
  const { dc, dr } = FACING_DELTA[start.facing];
  const stuck = stuckAtStart(grid, start);
  // a stuck start's first phase stands on its tile along its facing: it may try the tiles ahead and behind
  const triedFirst = (c: number, r: number): boolean =>
    stuck && Math.abs(c - start.col) === Math.abs(dc) && Math.abs(r - start.row) === Math.abs(dr);
  // a lane is named by its first tile (leftmost of a row lane, topmost of a column lane)
  const rowLaneOf = (c: number, r: number): number => {
    let k = c;
    while (at(k - 1, r)) k--;
    return r * cols + k;
  };
  const colLaneOf = (c: number, r: number): number => {
    let k = r;
    while (at(c, k - 1)) k--;
    return k * cols + c;
  };
  // the lanes pointing at tile i: the row lanes that end beside it, the column lanes that end above or below
  const pointing = (i: number): { byRow: number[]; byCol: number[] } => {
    const c = i % cols;
    const r = Math.floor(i / cols);
    return {
      byRow: [c - 1, c + 1].filter((k) => at(k, r)).map((k) => rowLaneOf(k, r)),
      byCol: [r - 1, r + 1].filter((k) => at(c, k)).map((k) => colLaneOf(c, k)),
    };
  };
  const forced = new Set(reaches.flatMap((tiles) => (tiles.length === 1 ? tiles : [])));
  const conditions: LaneCondition[] = [];
  let left = 0;
  for (const tiles of reaches) {
    if (tiles.some((i) => triedFirst(i % cols, Math.floor(i / cols)))) continue;
    left++;
    // the lanes pointing at some tile of the reach: one, or one of each axis, is an edge of the bipartite
    // lane graph; more choices are left out
    const byRow = new Set(tiles.flatMap((i) => pointing(i).byRow));
    const byCol = new Set(tiles.flatMap((i) => pointing(i).byCol));
    const [row] = byRow;
    const [col] = byCol;
    if (byRow.size <= 1 && byCol.size <= 1 && (row !== undefined || col !== undefined))
      conditions.push({ ...(row === undefined ? {} : { row }), ...(col === undefined ? {} : { col }) });
  }
  // the lanes of one axis that are the only ones pointing at any tile of a reach: a phase on one of them
  const rowSets: number[][] = [];
  const colSets: number[][] = [];
  for (const tiles of reaches) {
    const lanes = tiles.map(pointing);
    if (lanes.every((l) => l.byCol.length === 0)) rowSets.push([...new Set(lanes.flatMap((l) => l.byRow))]);
    if (lanes.every((l) => l.byRow.length === 0)) colSets.push([...new Set(lanes.flatMap((l) => l.byCol))]);
  }
  const forcedRows = disjoint(rowSets);
  const forcedCols = disjoint(colSets);
  const laneCover = laneMatching(free, cols, grid.rows, conditions);
  // the phases (runs between turns) cover the tiles and try every forced tile; a stuck start's first phase
  // tries only the two tiles along its facing, and one tile with nothing left to try needs no turn
  const coverTurns = !stuck ? laneCover - 1 : bound.tiles === 1 && left === 0 ? 0 : laneCover;
  const forcedLanes = Math.max(forcedRows, forcedCols);
  // each of those sets of one axis asks for a phase of its own, and a turn or two lie before and after each
  // of them; one more when the first phase (along the start's facing) is of the other axis
  const alongRows = dc !== 0;
  const forcedTurns = Math.max(
    forcedRows === 0 ? 0 : 2 * forcedRows - (alongRows ? 2 : 1),
    forcedCols === 0 ? 0 : 2 * forcedCols - (alongRows ? 1 : 2),
  );
  const turns = Math.max(bound.turns, coverTurns, forcedTurns);
  return {
    moves: bound.translations + turns + bumps,
    bound,
    edge,
    bumps,
    forced: forced.size,
    turns,
    laneCover,
    forcedLanes,
  };
}

/** How many of `sets` a greedy pick keeps pairwise disjoint, smallest first: a run needs as many lanes. */
function disjoint(sets: readonly (readonly number[])[]): number {
  const taken = new Set<number>();
  let count = 0;
  for (const set of [...sets].sort((a, b) => a.length - b.length))
    if (set.length > 0 && set.every((lane) => !taken.has(lane))) {
      for (const lane of set) taken.add(lane);
      count++;
    }
  return count;
}

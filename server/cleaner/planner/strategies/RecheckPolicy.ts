import { FACINGS, type Cell, type Facing } from "../../../../shared/tiles.js";
import type { ObstacleLedger } from "../ObstacleLedger.js";
import { TILE_CODE, type TileMap } from "../TileMap.js";

const { free: ZERO, clean: CLEAN, obstacle: OBSTACLE } = TILE_CODE;
/**
 * Two bumps of one tile from one heading whose elapsed times differ by more than this met the obstacle's
 * edge at different places: it moved. More than the simulator's 10 ms physics step, far less than the
 * 0.1 tile (50 ms) a slow cat walks in a second.
 */
const SAME_EDGE_MS = 15;
/**
 * A tile a moving object keeps blocking gets this many times maxRechecks rechecks before it is given up:
 * the object is known to leave, the tile is floor, and a ball rolling to and fro is there half the time.
 */
const MOVING_PATIENCE = 2;
/**
 * A moving object's tile is re-checked after a back-off doubled at each failed recheck, at most this many
 * times: an object that kept blocking the tile so often rolls to and fro across it, and a longer wait makes
 * the next try no likelier to find it gone (only the run longer). The robot often waits for it where it
 * stands (nextToRobot), so each failed recheck is a move.
 */
const MOVING_DOUBLINGS = 3;
/** the k-th of n rechecks of an object not known to move comes at fixedAfterMs × (k/n)^SPREAD */
const SPREAD = 1.5;

export interface RecheckOptions {
  /**
   * Learn per object (the collision names it), not only per tile (null, the default: every tile on its
   * own, as in 2018). An object met on the tile border (the bump stopped the robot before it moved) at two
   * places, two tiles or one tile from two sides, is furniture on the grid: fixed at once, no recheck (a
   * ball stops the robot right on a border only by chance). Else an object that stays where it was met is
   * fixed once a tile of it has been re-checked over this many ms: once when the bumps there were on the
   * tile border, else `maxRechecks` times (an off-grid box, or a ball that happens to be back each time),
   * at growing intervals, the last one this long after it was met. Then all its t and p tiles become x at
   * once and it is not re-checked again: one round of rechecks per object, not per tile. Long enough for a
   * slow cat to walk on and a bag to be picked up. An object seen to move (a tile of it found free, bumps
   * no fixed box can span, its edge met elsewhere from the same side, a touch where nothing fixed can)
   * keeps per-tile rechecks with back-off, MOVING_PATIENCE × `maxRechecks` of them; a tile it still blocks
   * after them is given up for the run but stays t, never x (it is floor).
   */
  fixedAfterMs?: number | null;
  /**
   * With objects: a fixed box covers every tile between the tiles where it was bumped, so the unknown
   * ones among them are its suspects at once, no bump needed (default true).
   */
  fillBoxes?: boolean;
}

/** What the robot reports about a collision. */
export interface Hit {
  /** the name of what it hit */
  object?: string | null;
  /** how far into the forward move it came (0: before the robot moved at all) */
  elapsedMs?: number | null;
  /** the robot's heading */
  facing?: Facing | null;
}

/** The map and ledger after something the policy learnt. */
export interface Learnt {
  map: TileMap;
  ledger: ObstacleLedger;
}

/**
 * How suspected obstacles are re-checked (R-AvoidMobile). A bumped tile becomes t; when its back-off is
 * over it becomes p and the robot may try it again. Tile by tile (no `fixedAfterMs`, or a collision that
 * names nothing): a tile whose recheck fails gets another chance until it has failed `maxRechecks`
 * rechecks, then it is x for good; `backoffMs` spaces them, backoffMs × 2^n after the n-th failed one,
 * giving a cat time to walk away. 2018 is `maxRechecks` 1, `backoffMs` 0 (report §2.2.1: a p that fails is
 * x). With `fixedAfterMs`, the policy learns per object (RecheckOptions): the default strategy's.
 */
export class RecheckPolicy {
  readonly fixedAfterMs: number | null;
  readonly fillBoxes: boolean;

  constructor(
    readonly maxRechecks: number,
    readonly backoffMs: number,
    options: RecheckOptions = {},
  ) {
    if (!Number.isInteger(maxRechecks) || maxRechecks < 1 || maxRechecks > 100)
      throw new RangeError(`maxRechecks must be an integer from 1 to 100, got ${maxRechecks}`);
    if (!(backoffMs >= 0) || !Number.isFinite(backoffMs))
      throw new RangeError(`the recheck back-off must be a finite number of ms >= 0, got ${backoffMs}`);
    const fixedAfterMs = options.fixedAfterMs ?? null;
    if (fixedAfterMs !== null && (!(fixedAfterMs >= 0) || !Number.isFinite(fixedAfterMs)))
      throw new RangeError(`fixedAfterMs must be a finite number of ms >= 0, got ${fixedAfterMs}`);
    this.fixedAfterMs = fixedAfterMs;
    this.fillBoxes = options.fillBoxes ?? true;
  }

  /** Whether objects are learnt about (else every tile on its own). */
  get byObject(): boolean {
    return this.fixedAfterMs !== null;
  }

  /**
   * The robot bumped into `cell` (the tile ahead of a forward move): into `hit.object` when the collision
   * names it, `hit.elapsedMs` into the move (0: it did not get going; null: unknown), heading `hit.facing`.
   */
  bump(map: TileMap, ledger: ObstacleLedger, cell: Cell, now: number, hit: Hit = {}): Learnt {
    const index = map.index(cell);
    const wasRecheck = map.get(cell) === "p";
    const named = this.byObject ? (hit.object ?? null) : null;
    const elapsedMs = hit.elapsedMs ?? null;
    const facing = hit.facing === undefined || hit.facing === null ? null : FACINGS.indexOf(hit.facing);
    const next = ledger.record(index, wasRecheck, now, named, {
      aligned: elapsedMs === 0,
      elapsedMs,
      facing,
    });
    const o = next.objectIndexAt(index);
    const known = next.objects[o];
    if (known === undefined) {
      // every tile on its own. obstacle(): 0 and 1 become t, p becomes x; suspect(): p back to t
      const chancesLeft = wasRecheck && next.failedRechecks(index) < this.maxRechecks;
      return { map: chancesLeft ? map.suspect(cell) : map.obstacle(cell), ledger: next };
    }
    // met again from the same side, its edge is somewhere else: it moved
    const before = ledger.lastHit(index);
    const shifted =
      ledger.objectIndexAt(index) === o &&
      elapsedMs !== null &&
      facing !== null &&
      before.facing === facing &&
      Math.abs(before.elapsedMs - elapsedMs) > SAME_EDGE_MS;
    if (!known.moving && (shifted || !this.spansOneBox(map, next, o))) {
      const moved = this.moved({ map, ledger: next }, o);
      return { map: moved.map.suspect(cell), ledger: moved.ledger };
    }
    if (known.fixed) return this.fillBox({ map: map.confirm(cell), ledger: next }, o, now);
    // met on the tile border at two places (two tiles, or one tile from two sides): the edges of furniture
    // standing on the grid. A ball stops the robot right on a border only by chance, twice hardly ever.
    if (!known.moving && this.onGrid(next, o))
      return this.fillBox(this.fixed({ map: map.confirm(cell), ledger: next }, o), o, now);
    const sameStory = wasRecheck && ledger.objectIndexAt(index) === o && !ledger.inferred(index);
    if (!known.moving && sameStory) {
      // still there: fixed after its last recheck (the time is up), else another one later
      const timeUp = now - ledger.firstBumpAt(index) >= (this.fixedAfterMs ?? 0);
      if (timeUp && next.failedRechecks(index) >= this.rechecksToFix(next, index))
        return this.fixed({ map: map.confirm(cell), ledger: next }, o);
      return { map: map.suspect(cell), ledger: next };
    }
    // a moving object's tile is floor: even given up after its rechecks it stays t (never saved as x)
    if (known.moving || wasRecheck) return { map: map.suspect(cell), ledger: next };
    return this.fillBox({ map: map.suspect(cell), ledger: next }, o, now);
  }

  /**
   * What the robot standing on `cell` tells: an object whose bumps span a box around this tile is no fixed
   * box (every tile of a fixed box is blocked). Called after every move; one look per known object.
   */
  observe(map: TileMap, ledger: ObstacleLedger, cell: Cell): Learnt {
    let out: Learnt = { map, ledger };
    if (!this.byObject) return out;
    ledger.objects.forEach((obj, o) => {
      const b = obj.box;
      if (obj.moving || !b) return;
      if (cell.col >= b.minCol && cell.col <= b.maxCol && cell.row >= b.minRow && cell.row <= b.maxRow)
        out = this.moved(out, o);
    });
    return out;
  }

  /** `name` touched the robot where nothing fixed can (during a turn, from behind): it moves. */
  sawMove(map: TileMap, ledger: ObstacleLedger, name: string): Learnt {
    if (!this.byObject) return { map, ledger };
    const next = ledger.sawMove(name);
    return this.moved({ map, ledger: next }, next.objectIndex(name));
  }

  /** When the tile at `index` may be re-checked again. */
  dueAt(ledger: ObstacleLedger, index: number): number {
    if (ledger.bumps(index) === 0) return -Infinity;
    const byBackoff = ledger.lastBumpAt(index) + this.backoffMs * 2 ** ledger.failedRechecks(index);
    const obj = ledger.objectAtTile(index);
    if (!this.byObject || obj === null) return byBackoff;
    // a moving object kept blocking it through all its rechecks: given up for this run
    if (obj.moving) {
      const failed = ledger.failedRechecks(index);
      if (failed >= this.maxRechecks * MOVING_PATIENCE) return Infinity;
      return ledger.lastBumpAt(index) + this.backoffMs * 2 ** Math.min(failed, MOVING_DOUBLINGS);
    }
    // not known to move: its rechecks spread over fixedAfterMs from when it was met, at uneven intervals
    // (growing), so that a ball rolling to and fro is not found back each time by chance
    const n = this.rechecksToFix(ledger, index);
    const k = Math.min(n, ledger.failedRechecks(index) + 1);
    return Math.max(byBackoff, ledger.firstBumpAt(index) + (this.fixedAfterMs ?? 0) * (k / n) ** SPREAD);
  }

  /**
   * recheck/1 on every t tile whose back-off is over. Returns the new map, how many tiles became p, and
   * when the next of the remaining t tiles falls due (null when none is left).
   */
  recheckDue(
    map: TileMap,
    ledger: ObstacleLedger,
    now: number,
  ): { map: TileMap; rechecked: number; nextDue: number | null } {
    let rechecked = 0;
    let nextDue: number | null = null;
    const out = map.recheckWhere((i) => {
      const due = this.dueAt(ledger, i);
      if (due <= now) rechecked++;
      else if (due < Infinity) nextDue = nextDue === null ? due : Math.min(nextDue, due);
      return due <= now;
    });
    return { map: out, rechecked, nextDue };
  }

  /**
   * How many failed rechecks of tile `index` make its object fixed: 1 on the grid (the recheck is the second
   * time it is met on the tile border), else maxRechecks.
   */
  private rechecksToFix(ledger: ObstacleLedger, index: number): number {
    return ledger.aligned(index) ? 1 : this.maxRechecks;
  }

  /** `object` was met on the tile border at two places: furniture standing on the grid. */
  private onGrid(ledger: ObstacleLedger, object: number): boolean {
    return ledger.alignedSides(object) >= 2;
  }

  /** `object` is fixed: every tile put down to it is x. */
  private fixed(from: Learnt, object: number): Learnt {
    const ledger = from.ledger.withObject(object, { fixed: true });
    let map = from.map;
    for (const i of ledger.tilesOf(object)) map = map.confirm(map.cellAt(i));
    return { map, ledger };
  }

  /**
   * A fixed box covers every tile between the tiles where it was bumped: the unknown ones are put down to
   * the same object without a bump (x when it is fixed, else suspects that share its fate).
   */
  private fillBox(from: Learnt, object: number, now: number): Learnt {
    const obj = from.ledger.objects[object];
    const box = obj?.box;
    if (!this.fillBoxes || !obj || !box || obj.moving) return from;
    let map = from.map;
    const { cols, cells } = map;
    const filled: number[] = [];
    for (let row = box.minRow; row <= box.maxRow; row++)
      for (let col = box.minCol; col <= box.maxCol; col++) {
        const i = row * cols + col;
        if (cells.charCodeAt(i) !== ZERO) continue;
        filled.push(i);
        map = obj.fixed ? map.confirm({ col, row }) : map.suspect({ col, row });
      }
    return { map, ledger: from.ledger.recordAll(filled, false, now, obj.name, { inferred: true }) };
  }

  /**
   * Tiles where `object` was bumped that one fixed box cannot cover: the smallest box around them holds a
   * tile the robot has cleaned (so the object was not there at some time).
   */
  private spansOneBox(map: TileMap, ledger: ObstacleLedger, object: number): boolean {
    const box = ledger.objects[object]?.box;
    if (!box) return true;
    const { cols, cells } = map;
    for (let row = box.minRow; row <= box.maxRow; row++)
      for (let col = box.minCol; col <= box.maxCol; col++)
        if (cells.charCodeAt(row * cols + col) === CLEAN) return false;
    return true;
  }

  /**
   * `object` moves: never fixed; its inferred tiles are unknown again, and its x tiles are suspects again
   * (re-checked while they have rechecks left; a moving object's tile is never an obstacle for good).
   */
  private moved(from: Learnt, object: number): Learnt {
    let ledger = from.ledger.withObject(object, { moving: true, fixed: false });
    let map = from.map;
    for (const i of ledger.tilesOf(object)) {
      const c = map.cellAt(i);
      if (ledger.inferred(i)) {
        ledger = ledger.forget(i);
        map = map.unknown(c);
      } else if (map.cells.charCodeAt(i) === OBSTACLE) map = map.unconfirm(c);
    }
    return { map, ledger };
  }
}

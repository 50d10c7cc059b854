import type { Cell } from "../../../../shared/tiles.js";
import type { ObstacleLedger } from "../ObstacleLedger.js";
import type { TileMap } from "../TileMap.js";

/**
 * How suspected obstacles are re-checked (R-AvoidMobile). A bumped tile becomes t; when the robot has
 * nothing better to do, t tiles become p and the robot tries them again. A tile whose recheck fails gets
 * another chance until it has failed `maxRechecks` rechecks, then it is x for good. `backoffMs` spaces the
 * rechecks of one tile: after its n-th bump it waits backoffMs × 2^(n-1) before it is tried again, giving a
 * cat time to walk away. 2018 is `maxRechecks` 1, `backoffMs` 0 (report §2.2.1: a p that fails is x).
 */
export class RecheckPolicy {
  constructor(
    readonly maxRechecks: number,
    readonly backoffMs: number,
  ) {
    if (!Number.isInteger(maxRechecks) || maxRechecks < 1 || maxRechecks > 100)
      throw new RangeError(`maxRechecks must be an integer from 1 to 100, got ${maxRechecks}`);
    if (!(backoffMs >= 0) || !Number.isFinite(backoffMs))
      throw new RangeError(`the recheck back-off must be a finite number of ms >= 0, got ${backoffMs}`);
  }

  /** The robot bumped into `cell` (the tile ahead of a forward move). */
  bump(
    map: TileMap,
    ledger: ObstacleLedger,
    cell: Cell,
    now: number,
  ): { map: TileMap; ledger: ObstacleLedger } {
    const index = map.index(cell);
    const wasRecheck = map.get(cell) === "p";
    const next = ledger.record(index, wasRecheck, now);
    const chancesLeft = wasRecheck && next.failedRechecks(index) < this.maxRechecks;
    // obstacle(): 0 and 1 become t, p becomes x; suspect(): p goes back to t for another recheck later
    return { map: chancesLeft ? map.suspect(cell) : map.obstacle(cell), ledger: next };
  }

  /** When the tile at `index` may be re-checked again. */
  dueAt(ledger: ObstacleLedger, index: number): number {
    const bumps = ledger.bumps(index);
    return bumps === 0 ? -Infinity : ledger.lastBumpAt(index) + this.backoffMs * 2 ** (bumps - 1);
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
      else nextDue = nextDue === null ? due : Math.min(nextDue, due);
      return due <= now;
    });
    return { map: out, rechecked, nextDue };
  }
}

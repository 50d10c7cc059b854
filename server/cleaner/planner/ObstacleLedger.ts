/**
 * What the cleaner remembers about each tile it bumped into during one run: how many times, how many of
 * those were failed rechecks (the tile was p), and when the last bump was. Immutable like the map: a bump
 * returns a new ledger (a bump is rare, a copy of three small typed arrays is cheap).
 */
export class ObstacleLedger {
  private constructor(
    private readonly bumpCounts: Uint8Array,
    private readonly failedCounts: Uint8Array,
    private readonly lastAt: Float64Array,
  ) {}

  static empty(tiles: number): ObstacleLedger {
    return new ObstacleLedger(new Uint8Array(tiles), new Uint8Array(tiles), new Float64Array(tiles));
  }

  get size(): number {
    return this.bumpCounts.length;
  }

  bumps(index: number): number {
    return this.bumpCounts[index] ?? 0;
  }

  failedRechecks(index: number): number {
    return this.failedCounts[index] ?? 0;
  }

  /** when the tile was last bumped (the session's clock), -Infinity when never */
  lastBumpAt(index: number): number {
    return this.bumps(index) > 0 ? (this.lastAt[index] as number) : -Infinity;
  }

  record(index: number, failedRecheck: boolean, now: number): ObstacleLedger {
    if (!(index >= 0 && index < this.size)) throw new RangeError(`tile index ${index} is outside the ledger`);
    const bumps = this.bumpCounts.slice();
    const failed = this.failedCounts.slice();
    const lastAt = this.lastAt.slice();
    bumps[index] = Math.min(255, this.bumps(index) + 1);
    if (failedRecheck) failed[index] = Math.min(255, this.failedRechecks(index) + 1);
    lastAt[index] = now;
    return new ObstacleLedger(bumps, failed, lastAt);
  }
}

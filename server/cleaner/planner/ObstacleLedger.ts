/** What the cleaner has learnt about one object it bumped into (the collision names it). */
export interface ObstacleObject {
  readonly name: string;
  /**
   * Seen to move: a tile where it was bumped was later found free, it was bumped at places one fixed box
   * cannot span, or it touched the robot where a fixed thing cannot (during a turn, behind the robot)
   */
  readonly moving: boolean;
  /** Confirmed fixed: bumped again at the same tile on a recheck, long enough after, never seen to move */
  readonly fixed: boolean;
}

const NONE = -1;

/**
 * What the cleaner remembers about the tiles it bumped into during one run, and about the objects that
 * were there: per tile how many bumps, how many of those were failed rechecks (the tile was p), when the
 * first and the last were, and which object the last one named. Immutable like the map: a bump returns a
 * new ledger (a bump is rare, a copy of a few typed arrays is cheap).
 */
export class ObstacleLedger {
  private constructor(
    private readonly bumpCounts: Uint8Array,
    private readonly failedCounts: Uint8Array,
    private readonly firstAt: Float64Array,
    private readonly lastAt: Float64Array,
    /** per tile: index into `objects` of the object last bumped there, NONE when never bumped */
    private readonly objectAt: Int32Array,
    readonly objects: readonly ObstacleObject[],
    /** the tiles bumped at least once, in the order of their first bump */
    readonly bumped: readonly number[],
  ) {}

  static empty(tiles: number): ObstacleLedger {
    return new ObstacleLedger(
      new Uint8Array(tiles),
      new Uint8Array(tiles),
      new Float64Array(tiles),
      new Float64Array(tiles),
      new Int32Array(tiles).fill(NONE),
      [],
      [],
    );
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

  /** when the object now attributed to the tile was first bumped there, -Infinity when never */
  firstBumpAt(index: number): number {
    return this.bumps(index) > 0 ? (this.firstAt[index] as number) : -Infinity;
  }

  /** the index in `objects` of the object last bumped at the tile, -1 when none */
  objectIndexAt(index: number): number {
    return this.objectAt[index] ?? NONE;
  }

  objectAtTile(index: number): ObstacleObject | null {
    return this.objects[this.objectIndexAt(index)] ?? null;
  }

  objectIndex(name: string): number {
    return this.objects.findIndex((o) => o.name === name);
  }

  /** the tiles whose last bump named object `object` (an index in `objects`) */
  tilesOf(object: number): number[] {
    return this.bumped.filter((i) => this.objectAt[i] === object);
  }

  /**
   * A bump at tile `index` into `object` (the collision's name; null when unknown), at `now`.
   * `failedRecheck`: the tile was p. A bump naming another object than the tile's last one starts the
   * tile's story again (first bump now, no failed rechecks).
   */
  record(index: number, failedRecheck: boolean, now: number, object: string | null = null): ObstacleLedger {
    if (!(index >= 0 && index < this.size)) throw new RangeError(`tile index ${index} is outside the ledger`);
    let objects = this.objects;
    let o = object === null ? NONE : this.objectIndex(object);
    if (object !== null && o === NONE) {
      objects = [...objects, { name: object, moving: false, fixed: false }];
      o = objects.length - 1;
    }
    const bumps = this.bumpCounts.slice();
    const failed = this.failedCounts.slice();
    const firstAt = this.firstAt.slice();
    const lastAt = this.lastAt.slice();
    const objectAt = this.objectAt.slice();
    const fresh = this.bumps(index) === 0 || this.objectIndexAt(index) !== o;
    bumps[index] = Math.min(255, this.bumps(index) + 1);
    if (fresh) {
      firstAt[index] = now;
      failed[index] = 0;
    }
    if (failedRecheck && !fresh) failed[index] = Math.min(255, this.failedRechecks(index) + 1);
    lastAt[index] = now;
    objectAt[index] = o;
    const bumped = this.bumps(index) === 0 ? [...this.bumped, index] : this.bumped;
    return new ObstacleLedger(bumps, failed, firstAt, lastAt, objectAt, objects, bumped);
  }

  /** The same ledger with object `object` (an index in `objects`) changed by `change`. */
  withObject(object: number, change: Partial<Omit<ObstacleObject, "name">>): ObstacleLedger {
    const current = this.objects[object];
    if (current === undefined) throw new RangeError(`no object ${object} in the ledger`);
    const next = { ...current, ...change };
    if (next.moving === current.moving && next.fixed === current.fixed) return this;
    const objects = this.objects.map((o, i) => (i === object ? next : o));
    return new ObstacleLedger(
      this.bumpCounts,
      this.failedCounts,
      this.firstAt,
      this.lastAt,
      this.objectAt,
      objects,
      this.bumped,
    );
  }

  /** `name` was seen to move (it touched the robot where nothing fixed can); unknown names are added. */
  sawMove(name: string): ObstacleLedger {
    const o = this.objectIndex(name);
    if (o !== NONE) return this.withObject(o, { moving: true, fixed: false });
    return new ObstacleLedger(
      this.bumpCounts,
      this.failedCounts,
      this.firstAt,
      this.lastAt,
      this.objectAt,
      [...this.objects, { name, moving: true, fixed: false }],
      this.bumped,
    );
  }
}

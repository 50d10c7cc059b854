/** What the cleaner has learnt about one object it bumped into (the collision names it). */
export interface ObstacleObject {
  readonly name: string;
  /**
   * Seen to move: a tile where it was bumped was later found free, it was bumped at places one fixed box
   * cannot span, or it touched the robot where nothing fixed can (during a turn, from behind)
   */
  readonly moving: boolean;
  /** Found fixed: still there on enough rechecks of one tile, long enough after it was first met */
  readonly fixed: boolean;
  /** the smallest box around every tile where it was bumped (one fixed box covers all of them) */
  readonly box: TileBox | null;
}

export interface TileBox {
  readonly minCol: number;
  readonly maxCol: number;
  readonly minRow: number;
  readonly maxRow: number;
}

export interface RecordOptions {
  /** the collision stopped the robot before it moved at all: the obstacle's edge is on the tile border */
  aligned?: boolean;
  /** how far into the move the collision came (ms), and the robot's heading (0..3 for n e s w) */
  elapsedMs?: number | null;
  facing?: number | null;
  /** not a bump: the tile is put down to the object because its box must cover it */
  inferred?: boolean;
}

const NONE = -1;
const ALIGNED = 1;
const INFERRED = 2;

/**
 * What the cleaner remembers about the tiles it bumped into during one run, and about the objects that
 * were there: per tile how many bumps, how many of those were failed rechecks (the tile was p), when the
 * first and the last were, which object the last one named, and whether every bump there stopped the robot
 * on the tile border. Immutable like the map: a bump returns a new ledger (a bump is rare, a copy of a few
 * typed arrays is cheap).
 */
export class ObstacleLedger {
  private constructor(
    /** the map's width, to tell a tile's column and row from its index */
    private readonly cols: number,
    private readonly bumpCounts: Uint8Array,
    private readonly failedCounts: Uint8Array,
    private readonly firstAt: Float64Array,
    private readonly lastAt: Float64Array,
    /** per tile: index into `objects` of the object last bumped there, NONE when never bumped */
    private readonly objectAt: Int32Array,
    /** per tile: ALIGNED and INFERRED bits */
    private readonly flags: Uint8Array,
    /** per tile: the last bump's elapsed ms (NaN: unknown) and heading (-1: unknown) */
    private readonly lastElapsed: Float64Array,
    private readonly lastFacing: Int8Array,
    /** per tile: bit f set when a bump from heading f stopped the robot on the tile border */
    private readonly alignedFrom: Uint8Array,
    readonly objects: readonly ObstacleObject[],
    /** the tiles with an entry, in the order of their first bump */
    readonly bumped: readonly number[],
  ) {}

  /** A ledger for a map of `tiles` tiles, `cols` of them per row (default: one row). */
  static empty(tiles: number, cols = tiles): ObstacleLedger {
    if (!Number.isInteger(cols) || cols < 1 || tiles % cols !== 0)
      throw new RangeError(`a ledger of ${tiles} tiles cannot have rows of ${cols}`);
    return new ObstacleLedger(
      cols,
      new Uint8Array(tiles),
      new Uint8Array(tiles),
      new Float64Array(tiles),
      new Float64Array(tiles),
      new Int32Array(tiles).fill(NONE),
      new Uint8Array(tiles),
      new Float64Array(tiles).fill(NaN),
      new Int8Array(tiles).fill(-1),
      new Uint8Array(tiles),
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

  /** when the object now put down to the tile was first met there, -Infinity when never */
  firstBumpAt(index: number): number {
    return this.bumps(index) > 0 ? (this.firstAt[index] as number) : -Infinity;
  }

  /** every bump at the tile stopped the robot before it moved (grid-aligned furniture does that) */
  aligned(index: number): boolean {
    return this.bumps(index) > 0 && ((this.flags[index] as number) & ALIGNED) !== 0;
  }

  /** the tile was never bumped: it is the object's because its box must cover it */
  inferred(index: number): boolean {
    return this.bumps(index) > 0 && ((this.flags[index] as number) & INFERRED) !== 0;
  }

  /** the last bump at the tile: how far into the move it came (NaN: unknown) and the heading (-1: unknown) */
  lastHit(index: number): { elapsedMs: number; facing: number } {
    return { elapsedMs: this.lastElapsed[index] ?? NaN, facing: this.lastFacing[index] ?? -1 };
  }

  /**
   * How many times object `object` was met on the tile grid at a different tile or from a different side:
   * the (tile, heading) pairs of its bumped tiles whose every bump stopped the robot on the tile border.
   */
  alignedSides(object: number): number {
    let n = 0;
    for (const i of this.tilesOf(object)) {
      if (!this.aligned(i) || this.inferred(i)) continue;
      for (let m = this.alignedFrom[i] as number; m !== 0; m &= m - 1) n++;
    }
    return n;
  }

  /** the index in `objects` of the object last met at the tile, -1 when none */
  objectIndexAt(index: number): number {
    return this.objectAt[index] ?? NONE;
  }

  objectAtTile(index: number): ObstacleObject | null {
    return this.objects[this.objectIndexAt(index)] ?? null;
  }

  objectIndex(name: string): number {
    return this.objects.findIndex((o) => o.name === name);
  }

  /** the tiles now put down to object `object` (an index in `objects`) */
  tilesOf(object: number): number[] {
    return this.bumped.filter((i) => this.objectAt[i] === object);
  }

  /**
   * A bump at tile `index` into `object` (the collision's name; null when unknown), at `now`.
   * `failedRecheck`: the tile was p. A bump naming another object than the tile's last one, or the first
   * real bump of an inferred tile, starts the tile's story again (first bump now, no failed rechecks).
   */
  record(
    index: number,
    failedRecheck: boolean,
    now: number,
    object: string | null = null,
    options: RecordOptions = {},
  ): ObstacleLedger {
    return this.recordAll([index], failedRecheck, now, object, options);
  }

  /** `record` for several different tiles at once, with one copy of the ledger (a box filled in). */
  recordAll(
    indices: readonly number[],
    failedRecheck: boolean,
    now: number,
    object: string | null = null,
    options: RecordOptions = {},
  ): ObstacleLedger {
    if (indices.length === 0) return this;
    for (const index of indices)
      if (!(index >= 0 && index < this.size))
        throw new RangeError(`tile index ${index} is outside the ledger`);
    let objects = this.objects;
    let o = object === null ? NONE : this.objectIndex(object);
    if (object !== null && o === NONE) {
      objects = [...objects, { name: object, moving: false, fixed: false, box: null }];
      o = objects.length - 1;
    }
    const obj = objects[o];
    if (obj !== undefined) {
      let box = obj.box;
      for (const index of indices) box = grow(box, index % this.cols, Math.floor(index / this.cols));
      objects = objects.map((x, i) => (i === o ? { ...obj, box } : x));
    }
    const bumps = this.bumpCounts.slice();
    const failed = this.failedCounts.slice();
    const firstAt = this.firstAt.slice();
    const lastAt = this.lastAt.slice();
    const objectAt = this.objectAt.slice();
    const flags = this.flags.slice();
    const lastElapsed = this.lastElapsed.slice();
    const lastFacing = this.lastFacing.slice();
    const alignedFrom = this.alignedFrom.slice();
    const inferred = options.inferred === true;
    const aligned = options.aligned === true ? ALIGNED : 0;
    const facing = options.facing ?? -1;
    const side = aligned !== 0 && !inferred && facing >= 0 ? 1 << facing : 0;
    let bumped = this.bumped;
    for (const index of indices) {
      lastElapsed[index] = options.elapsedMs ?? NaN;
      lastFacing[index] = options.facing ?? -1;
      const fresh =
        this.bumps(index) === 0 || this.objectIndexAt(index) !== o || (this.inferred(index) && !inferred);
      bumps[index] = Math.min(255, this.bumps(index) + 1);
      if (fresh) {
        firstAt[index] = now;
        failed[index] = 0;
        flags[index] = aligned | (inferred ? INFERRED : 0);
        alignedFrom[index] = side;
      } else {
        if (failedRecheck) failed[index] = Math.min(255, this.failedRechecks(index) + 1);
        flags[index] = (flags[index] as number) & (aligned | INFERRED);
        alignedFrom[index] = aligned ? (alignedFrom[index] as number) | side : 0;
      }
      lastAt[index] = now;
      objectAt[index] = o;
      if (this.bumps(index) === 0) bumped = [...bumped, index];
    }
    return new ObstacleLedger(
      this.cols,
      bumps,
      failed,
      firstAt,
      lastAt,
      objectAt,
      flags,
      lastElapsed,
      lastFacing,
      alignedFrom,
      objects,
      bumped,
    );
  }

  /** The tile has no entry any more (an inferred tile of an object that turned out to move). */
  forget(index: number): ObstacleLedger {
    if (this.bumps(index) === 0) return this;
    const bumps = this.bumpCounts.slice();
    const objectAt = this.objectAt.slice();
    const flags = this.flags.slice();
    bumps[index] = 0;
    objectAt[index] = NONE;
    flags[index] = 0;
    const bumped = this.bumped.filter((i) => i !== index);
    return new ObstacleLedger(
      this.cols,
      bumps,
      this.failedCounts,
      this.firstAt,
      this.lastAt,
      objectAt,
      flags,
      this.lastElapsed,
      this.lastFacing,
      this.alignedFrom,
      this.objects,
      bumped,
    );
  }

  /** The same ledger with object `object` (an index in `objects`) changed by `change`. */
  withObject(object: number, change: Partial<Pick<ObstacleObject, "moving" | "fixed">>): ObstacleLedger {
    const current = this.objects[object];
    if (current === undefined) throw new RangeError(`no object ${object} in the ledger`);
    const next = { ...current, ...change };
    if (next.moving === current.moving && next.fixed === current.fixed) return this;
    return this.withObjects(this.objects.map((o, i) => (i === object ? next : o)));
  }

  /** `name` was seen to move (it touched the robot where nothing fixed can); an unknown name is added. */
  sawMove(name: string): ObstacleLedger {
    const o = this.objectIndex(name);
    if (o !== NONE) return this.withObject(o, { moving: true, fixed: false });
    return this.withObjects([...this.objects, { name, moving: true, fixed: false, box: null }]);
  }

  private withObjects(objects: readonly ObstacleObject[]): ObstacleLedger {
    return new ObstacleLedger(
      this.cols,
      this.bumpCounts,
      this.failedCounts,
      this.firstAt,
      this.lastAt,
      this.objectAt,
      this.flags,
      this.lastElapsed,
      this.lastFacing,
      this.alignedFrom,
      objects,
      this.bumped,
    );
  }
}

function grow(box: TileBox | null, col: number, row: number): TileBox {
  if (box === null) return { minCol: col, maxCol: col, minRow: row, maxRow: row };
  return {
    minCol: Math.min(box.minCol, col),
    maxCol: Math.max(box.maxCol, col),
    minRow: Math.min(box.minRow, row),
    maxRow: Math.max(box.maxRow, row),
  };
}

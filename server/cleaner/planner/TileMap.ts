import { TILE_STATES, type Cell, type TileState } from "../../../shared/tiles.js";

/**
 * The char code of each tile state in `TileMap.cells`, for the planner's inner loops (`charCodeAt` is as
 * cheap as a typed-array read); one table, so no module spells them again.
 */
export const TILE_CODE = {
  /** 0: not cleaned yet */
  free: 0x30,
  /** 1: cleaned */
  clean: 0x31,
  /** x: an obstacle for sure */
  obstacle: 0x78,
  /** t: a suspected obstacle, waiting for its recheck */
  suspect: 0x74,
  /** p: a suspect being re-checked, walkable */
  recheck: 0x70,
} as const;
const CODE_FREE = TILE_CODE.free;
const CODE_CLEAN = TILE_CODE.clean;
const CODE_SUSPECT = TILE_CODE.recheck;
const VALID_CELLS = /^[01xtp]*$/;

/** A tile code (a char code of `cells`) the robot may drive onto: 0, 1 and p (report §4.1, isWalkable/1). */
export function isWalkableCode(code: number): boolean {
  return code === CODE_FREE || code === CODE_CLEAN || code === CODE_SUSPECT;
}

/**
 * What the cleaner believes about the floor, one character per tile, row by row (`cells[row * cols + col]`).
 * Immutable: every transition of report §2.2.1 returns a new map, so a planner can never corrupt the
 * session's map and a search never needs a copy. A string is immutable for free and `charCodeAt` is as
 * cheap as a typed-array read in the planner's inner loop.
 */
export class TileMap {
  /** `codes`, made on first use (a private field: two equal maps stay equal whether searched or not) */
  #codes: Uint8Array | null = null;

  private constructor(
    readonly cols: number,
    readonly rows: number,
    readonly cells: string,
  ) {}

  /** Validate and wrap: `cells` holds cols × rows characters out of 0, 1, x, t, p. */
  static of(cols: number, rows: number, cells: string): TileMap {
    if (!Number.isInteger(cols) || !Number.isInteger(rows) || cols < 1 || rows < 1)
      throw new RangeError(`a map needs positive integer dimensions, got ${cols}×${rows}`);
    if (cells.length !== cols * rows)
      throw new RangeError(`a ${cols}×${rows} map needs ${cols * rows} tiles, got ${cells.length}`);
    if (!VALID_CELLS.test(cells)) throw new RangeError(`tiles must be one of ${TILE_STATES.join(", ")}`);
    return new TileMap(cols, rows, cells);
  }

  static empty(cols: number, rows: number): TileMap {
    return TileMap.of(cols, rows, "0".repeat(Math.max(0, cols * rows)));
  }

  /** One string per row, as `toRows()` writes them. */
  static fromRows(rows: readonly string[]): TileMap {
    const first = rows[0];
    if (first === undefined) throw new RangeError("a map needs at least one row");
    rows.forEach((r, i) => {
      if (r.length !== first.length)
        throw new RangeError(`row ${i} has ${r.length} tiles, row 0 has ${first.length}`);
    });
    return TileMap.of(first.length, rows.length, rows.join(""));
  }

  /** A saved map (report §2.3): its obstacles are kept, every other tile starts uncleaned. */
  static fromSaved(rows: readonly string[]): TileMap {
    const map = TileMap.fromRows(rows);
    return new TileMap(map.cols, map.rows, map.cells.replace(/[^x]/g, "0"));
  }

  get size(): number {
    return this.cells.length;
  }

  /**
   * The tiles' char codes (TILE_CODE) in a typed array, for the searches' inner loops, made once per map: a
   * rollout (strategies/rollout.ts) searches a believed map of its own in the same form, mutated in place.
   * Never written: the map stays immutable.
   */
  get codes(): Uint8Array {
    if (this.#codes === null) {
      const { cells } = this;
      const codes = new Uint8Array(cells.length);
      // the tiles are ASCII (of() checks): a char code is a byte. A loop, not a module-level TextEncoder:
      // the planner keeps no state at module level (moduleState.test.ts)
      for (let i = 0; i < cells.length; i++) codes[i] = cells.charCodeAt(i);
      this.#codes = codes;
    }
    return this.#codes;
  }

  contains(cell: Cell): boolean {
    return (
      Number.isInteger(cell.col) &&
      Number.isInteger(cell.row) &&
      cell.col >= 0 &&
      cell.row >= 0 &&
      cell.col < this.cols &&
      cell.row < this.rows
    );
  }

  index(cell: Cell): number {
    if (!this.contains(cell))
      throw new RangeError(`tile (${cell.col},${cell.row}) is outside the ${this.cols}×${this.rows} map`);
    return cell.row * this.cols + cell.col;
  }

  cellAt(index: number): Cell {
    return { col: index % this.cols, row: Math.floor(index / this.cols) };
  }

  get(cell: Cell): TileState {
    return this.cells[this.index(cell)] as TileState;
  }

  /** Outside the room is never walkable. */
  isWalkable(cell: Cell): boolean {
    return this.contains(cell) && isWalkableCode(this.cells.charCodeAt(this.index(cell)));
  }

  count(state: TileState): number {
    let n = 0;
    for (let i = this.cells.indexOf(state); i >= 0; i = this.cells.indexOf(state, i + 1)) n++;
    return n;
  }

  /** visit/1: the robot stood on the tile, so 0 and p become 1. */
  visit(cell: Cell): TileMap {
    const s = this.get(cell);
    return s === "0" || s === "p" ? this.with(cell, "1") : this;
  }

  /** obstacle/1: the robot bumped into the tile: 0 and 1 become t (maybe mobile), p becomes x (confirmed). */
  obstacle(cell: Cell): TileMap {
    const s = this.get(cell);
    if (s === "p") return this.with(cell, "x");
    return s === "0" || s === "1" ? this.with(cell, "t") : this;
  }

  /** Our mobile-obstacle policy: a failed recheck that still has chances left sends p (or 0, 1) back to t. */
  suspect(cell: Cell): TileMap {
    return isWalkableCode(this.cells.charCodeAt(this.index(cell))) ? this.with(cell, "t") : this;
  }

  /** A fixed obstacle for sure (our policy: a confirmed fixed object): 0, 1, t and p become x. */
  confirm(cell: Cell): TileMap {
    const s = this.get(cell);
    return s === "x" ? this : this.with(cell, "x");
  }

  /** An x that turned out to be a mobile obstacle's: a suspect again (t), to be re-checked. */
  unconfirm(cell: Cell): TileMap {
    return this.get(cell) === "x" ? this.with(cell, "t") : this;
  }

  /** A suspect or obstacle that was only inferred, never bumped, whose object moves: unknown again (0). */
  unknown(cell: Cell): TileMap {
    const s = this.get(cell);
    return s === "t" || s === "p" || s === "x" ? this.with(cell, "0") : this;
  }

  /** recheck/1: a t tile becomes p, walkable again, to be re-checked. */
  recheck(cell: Cell): TileMap {
    return this.get(cell) === "t" ? this.with(cell, "p") : this;
  }

  /** recheck/1 on every t tile whose index `due` accepts, in one pass over the map. */
  recheckWhere(due: (index: number) => boolean): TileMap {
    let cells = "";
    let from = 0;
    for (let i = this.cells.indexOf("t"); i >= 0; i = this.cells.indexOf("t", i + 1)) {
      if (!due(i)) continue;
      cells += this.cells.slice(from, i) + "p";
      from = i + 1;
    }
    return from === 0 ? this : new TileMap(this.cols, this.rows, cells + this.cells.slice(from));
  }

  /** Every t becomes p (report §2.2.1: no 0 left to clean, re-check every suspected obstacle). */
  recheckAll(): TileMap {
    return this.cells.includes("t")
      ? new TileMap(this.cols, this.rows, this.cells.replaceAll("t", "p"))
      : this;
  }

  toRows(): string[] {
    const out: string[] = [];
    for (let r = 0; r < this.rows; r++) out.push(this.cells.slice(r * this.cols, (r + 1) * this.cols));
    return out;
  }

  /** What R-Map saves: confirmed obstacles (x) and 0 everywhere else. */
  toSavedRows(): string[] {
    return this.toRows().map((r) => r.replace(/[^x]/g, "0"));
  }

  private with(cell: Cell, state: TileState): TileMap {
    const i = this.index(cell);
    return new TileMap(this.cols, this.rows, this.cells.slice(0, i) + state + this.cells.slice(i + 1));
  }
}

import { BinaryHeap } from "./BinaryHeap.js";
import { StateSearch } from "./StateSearch.js";

/** The 2018 A*'s bookkeeping (astar2018.ts), per state (tile × 4 + facing) unless said otherwise. */
export interface Scratch2018 {
  size: number;
  /** the state it was generated from, -1 for the start */
  parent: Int32Array;
  /** the move that generated it (index into astar2018's MOVE_OF) */
  via: Uint8Array;
  /** the moves from the start (g; a state is never re-opened, so it is set once) */
  depth: Int32Array;
  /** generation stamp when the state is on the visited list */
  state: Uint32Array;
  /** per tile: generation stamp when some state of the tile is on the visited list */
  tile: Uint32Array;
  gen: number;
  readonly heap: BinaryHeap;
}

/**
 * The planner's reusable memory: the searches run after every move, and allocating their arrays each time
 * would dominate a large room. It is owned by whoever plans (one per strategy instance, so per session),
 * never by a module, so two sessions (a fleet in one process) never share or race on it. Each piece is
 * lent out while in use; a nested call while it is lent gets fresh memory instead (correct, only slower).
 */
export class SearchScratch {
  private search: StateSearch | null = null;
  private searchBusy = false;
  private flood: Int32Array | null = null;
  private astar2018: Scratch2018 | null = null;

  /** Run `fn` with a state search sized for `tiles` tiles. */
  withSearch<T>(tiles: number, fn: (search: StateSearch) => T): T {
    if (this.searchBusy) return fn(new StateSearch().ensure(tiles));
    this.search ??= new StateSearch();
    this.searchBusy = true;
    try {
      return fn(this.search.ensure(tiles));
    } finally {
      this.searchBusy = false;
    }
  }

  /** A flood-fill queue of at least `size` entries, lent until `giveBackFlood`. */
  takeFlood(size: number): Int32Array {
    const queue = this.flood !== null && this.flood.length >= size ? this.flood : new Int32Array(size);
    this.flood = null;
    return queue;
  }

  giveBackFlood(queue: Int32Array): void {
    this.flood = queue;
  }

  /** The 2018 A*'s arrays for `tiles` tiles, with a fresh generation stamp (its entries read as unset). */
  take2018(tiles: number): Scratch2018 {
    let s = this.astar2018;
    this.astar2018 = null;
    if (s === null || s.size < tiles || s.gen >= 0xfffffffe)
      s = {
        size: tiles,
        parent: new Int32Array(tiles * 4),
        via: new Uint8Array(tiles * 4),
        depth: new Int32Array(tiles * 4),
        state: new Uint32Array(tiles * 4),
        tile: new Uint32Array(tiles),
        gen: 0,
        heap: new BinaryHeap(),
      };
    s.gen++;
    return s;
  }

  giveBack2018(s: Scratch2018): void {
    this.astar2018 = s;
  }
}

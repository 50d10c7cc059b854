import type { TourCosts } from "./tourCosts.js";

/** Nearest neighbour: from the start, always the cheapest sweep next (either way round). */
export function greedyOrder(costs: TourCosts): number[] {
  const m = costs.size;
  const used = new Uint8Array(m >> 1);
  const order: number[] = [];
  const { first, list } = costs;
  let prev = m;
  for (let k = 0; k < m >> 1; k++) {
    let best = -1;
    let bestCost = Infinity;
    // the neighbour list first; a scan of every sweep only when all of those are swept already
    for (let q = first[prev] as number; q < (first[prev + 1] as number); q++) {
      const id = list[q] as number;
      if (used[id >> 1] === 1) continue;
      const c = costs.at(prev, id);
      if (c < bestCost) {
        bestCost = c;
        best = id;
      }
    }
    if (best < 0)
      for (let id = 0; id < m; id++) {
        if (used[id >> 1] === 1) continue;
        const c = costs.at(prev, id);
        if (c < bestCost) {
          bestCost = c;
          best = id;
        }
      }
    used[best >> 1] = 1;
    order.push(best);
    prev = best;
  }
  return order;
}

/**
 * An order being improved: oriented ids in `order`, `pos` the index of each segment, start and end node m
 * before and after. Owns its arrays (one per search); no closures, as the search evaluates millions of moves.
 */
class OrderSearch {
  readonly order: Int32Array;
  private readonly pos: Int32Array;
  private readonly scratch: Int32Array;
  private readonly len: number;
  private readonly m: number;
  /** segments whose neighbourhood is to be searched (a queue, `queued` marking who is in it) */
  private readonly active: Int32Array;
  private readonly queued: Uint8Array;
  private qHead = 0;
  private qSize = 0;
  /** the kicks' pseudo-random state (xorshift): the same plan on every run */
  private seed = 0x2545f491;
  left: number;

  constructor(
    private readonly costs: TourCosts,
    start: readonly number[],
    budget: number,
  ) {
    this.m = costs.size;
    this.len = start.length;
    this.order = Int32Array.from(start);
    this.pos = new Int32Array(this.m >> 1).fill(-1);
    this.scratch = new Int32Array(this.len);
    for (let i = 0; i < this.len; i++) this.pos[(start[i] as number) >> 1] = i;
    this.active = new Int32Array(Math.max(1, this.len));
    this.queued = new Uint8Array(this.m >> 1);
    this.left = budget;
  }

  /** Queue the segment at index i for another look (out of range: nothing). */
  private touch(i: number): void {
    if (i < 0 || i >= this.len) return;
    const s = (this.order[i] as number) >> 1;
    if (this.queued[s] === 1) return;
    this.queued[s] = 1;
    this.active[(this.qHead + this.qSize) % this.len] = s;
    this.qSize++;
  }

  private prevOf(i: number): number {
    return i === 0 ? this.m : (this.order[i - 1] as number);
  }

  private nextOf(i: number): number {
    return i === this.len - 1 ? this.m : (this.order[i + 1] as number);
  }

  /** The index of `id` when it is in the order that way round, else -1 (m: -1 too; it is no sweep). */
  private indexOf(id: number): number {
    if (id >= this.m) return -1;
    const i = this.pos[id >> 1] as number;
    return i >= 0 && this.order[i] === id ? i : -1;
  }

  /** Reverse order[i..j], each sweep turned round. */
  private reverse(i: number, j: number): void {
    const { order, pos } = this;
    for (let a = i, b = j; a <= b; a++, b--) {
      const x = (order[a] as number) ^ 1;
      const y = (order[b] as number) ^ 1;
      order[a] = y;
      order[b] = x;
    }
    for (let a = i; a <= j; a++) pos[(order[a] as number) >> 1] = a;
  }

  /** 2-opt: reversing order[i..j] gives prev(i) → order[j]^1 and order[i]^1 → next(j); true when it paid. */
  private tryReverse(i: number, j: number): boolean {
    this.left--;
    const c = this.costs;
    const prev = this.prevOf(i);
    const next = this.nextOf(j);
    const a = this.order[i] as number;
    const b = this.order[j] as number;
    const delta = c.at(prev, b ^ 1) + c.at(a ^ 1, next) - c.at(prev, a) - c.at(b, next);
    if (delta >= 0) return false;
    this.reverse(i, j);
    this.touch(i - 1);
    this.touch(i);
    this.touch(j);
    this.touch(j + 1);
    return true;
  }

  /** 2-opt moves whose new edge leaves `i`'s predecessor for one of its neighbours, or enters `j`'s successor. */
  private twoOpt(i: number): boolean {
    const { first, list } = this.costs;
    const prev = this.prevOf(i);
    for (let q = first[prev] as number; q < (first[prev + 1] as number); q++) {
      // the neighbour c after prev: order[j] = c ^ 1 reversed brings it there
      const j = this.indexOf((list[q] as number) ^ 1);
      if (j >= i && this.tryReverse(i, j)) return true;
    }
    // by symmetry, the cheapest predecessors of x are the neighbours of x ^ 1, turned round
    const x = this.order[i] as number;
    for (let q = first[x ^ 1] as number; q < (first[(x ^ 1) + 1] as number); q++) {
      // reversing order[k..i-1] puts order[k] ^ 1 just before x
      const k = this.indexOf(list[q] as number);
      if (k >= 0 && k < i && this.tryReverse(k, i - 1)) return true;
    }
    return false;
  }

  /**
   * Or-opt: the block order[i..i+k-1] moved into the gap before index g (0..len, outside the block), as it
   * is or turned round; true when it paid.
   */
  private tryMove(i: number, k: number, g: number, removed: number): boolean {
    if (g >= i && g <= i + k) return false;
    this.left--;
    const c = this.costs;
    const head = this.order[i] as number;
    const tail = this.order[i + k - 1] as number;
    const a = g === 0 ? this.m : (this.order[g - 1] as number);
    const b = g === this.len ? this.m : (this.order[g] as number);
    const kept = c.at(a, b);
    const straight = c.at(a, head) + c.at(tail, b) - kept;
    const flipped = c.at(a, tail ^ 1) + c.at(head ^ 1, b) - kept;
    const flip = flipped < straight;
    if ((flip ? flipped : straight) - removed >= 0) return false;
    // the segments whose edges change: around the block's old place and its new one
    const around = [i - 1, i + k, g - 1, g];
    for (let t = 0; t < 4; t++) this.touch(around[t] as number);
    this.move(i, k, g, flip);
    const at = g > i ? g - k : g;
    this.touch(at);
    this.touch(at + k - 1);
    return true;
  }

  private move(i: number, k: number, g: number, flip: boolean): void {
    const { order, pos, scratch } = this;
    // the block, in its new direction
    for (let t = 0; t < k; t++)
      scratch[t] = flip ? (order[i + k - 1 - t] as number) ^ 1 : (order[i + t] as number);
    if (g > i) {
      // shift order[i+k..g-1] left by k, the block after them
      order.copyWithin(i, i + k, g);
      for (let t = 0; t < k; t++) order[g - k + t] = scratch[t] as number;
      for (let a = i; a < g; a++) pos[(order[a] as number) >> 1] = a;
    } else {
      order.copyWithin(g + k, g, i);
      for (let t = 0; t < k; t++) order[g + t] = scratch[t] as number;
      for (let a = g; a < i + k; a++) pos[(order[a] as number) >> 1] = a;
    }
  }

  /** Or-opt moves of the block starting at i whose new edges are neighbour edges, or the ends of the order. */
  private orOpt(i: number, k: number): boolean {
    if (i + k > this.len) return false;
    const c = this.costs;
    const { first, list } = c;
    const head = this.order[i] as number;
    const tail = this.order[i + k - 1] as number;
    const prev = this.prevOf(i);
    const next = i + k === this.len ? this.m : (this.order[i + k] as number);
    const removed = c.at(prev, head) + c.at(tail, next) - c.at(prev, next);
    // gaps after a sweep that has the block's head (or tail turned round) among its cheap successors: by
    // symmetry those sweeps are the neighbours of head ^ 1 (or of tail) turned round
    for (let t = 0; t < 2; t++) {
      const from = t === 0 ? head ^ 1 : tail;
      for (let q = first[from] as number; q < (first[from + 1] as number); q++) {
        const a = this.indexOf((list[q] as number) ^ 1);
        if (a >= 0 && this.tryMove(i, k, a + 1, removed)) return true;
      }
      // gaps before a cheap successor of the block's tail (or of its head turned round)
      const to = t === 0 ? tail : head ^ 1;
      for (let q = first[to] as number; q < (first[to + 1] as number); q++) {
        const b = this.indexOf(list[q] as number);
        if (b >= 0 && this.tryMove(i, k, b, removed)) return true;
      }
    }
    return this.tryMove(i, k, 0, removed) || this.tryMove(i, k, this.len, removed);
  }

  /** 2-opt and or-opt (one to three sweeps) round every queued segment until none improves or the budget ends. */
  private descend(): void {
    while (this.qSize > 0 && this.left > 0) {
      const s = this.active[this.qHead] as number;
      this.qHead = (this.qHead + 1) % this.len;
      this.qSize--;
      this.queued[s] = 0;
      const i = this.pos[s] as number;
      if (this.twoOpt(i)) continue;
      for (let k = 1; k <= 3; k++) if (this.orOpt(this.pos[s] as number, k)) break;
    }
  }

  private random(bound: number): number {
    let x = this.seed;
    x ^= x << 13;
    x ^= x >>> 17;
    x ^= x << 5;
    this.seed = x >>> 0;
    return this.seed % bound;
  }

  /** The estimated moves of the order as it stands. */
  total(): number {
    let sum = 0;
    let prev = this.m;
    for (let i = 0; i < this.len; i++) {
      sum += this.costs.at(prev, this.order[i] as number);
      prev = this.order[i] as number;
    }
    return sum + this.costs.at(prev, this.m);
  }

  /**
   * The local search from every segment, then iterated: a kick (a short stretch moved past the next one,
   * sometimes turned round: a double bridge, which 2-opt and or-opt cannot undo in one move), the local
   * search round it, kept when the order got no dearer, else undone; until the budget is spent.
   */
  run(): void {
    for (let i = 0; i < this.len; i++) this.touch(i);
    this.descend();
    if (this.len < 4) return;
    const best = this.order.slice();
    let bestCost = this.total();
    while (this.left > 0) {
      const span = Math.min(8, this.len >> 1);
      const k1 = 1 + this.random(span);
      const k2 = 1 + this.random(span);
      const p = this.random(this.len - k1 - k2 + 1);
      this.move(p, k1, p + k1 + k2, this.random(2) === 1);
      for (let i = p - 1; i <= p + k1 + k2; i++) this.touch(i);
      this.descend();
      this.left -= this.len;
      const c = this.total();
      if (c <= bestCost) {
        bestCost = c;
        best.set(this.order);
      } else {
        this.order.set(best);
        for (let i = 0; i < this.len; i++) this.pos[(this.order[i] as number) >> 1] = i;
        // an undone kick leaves nothing queued that matters
        while (this.qSize > 0) {
          this.queued[this.active[this.qHead] as number] = 0;
          this.qHead = (this.qHead + 1) % this.len;
          this.qSize--;
        }
      }
    }
  }
}

/**
 * Local search on an order within `budget` evaluated moves (deterministic: a count, not a clock): 2-opt
 * (reverse a stretch of the order, each sweep in it turned the other way) and or-opt (move one to three
 * consecutive sweeps elsewhere, either way round), first improvement, trying only moves whose new edge is a
 * neighbour-list edge (and the two ends of the order), until no move improves or the budget is spent. Each
 * move is priced by its delta (the edges it removes and adds), never by re-costing the whole order.
 */
export function improveOrder(costs: TourCosts, start: readonly number[], budget: number): number[] {
  const search = new OrderSearch(costs, start, budget);
  search.run();
  return Array.from(search.order);
}

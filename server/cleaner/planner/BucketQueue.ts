/**
 * A monotone priority queue for integer keys that never fall below the last popped key and never exceed
 * it by more than `span` (Dial's algorithm): Dijkstra over integer move costs, `span` the dearest move.
 * Push and pop are O(1), against O(log n) for the BinaryHeap. Keys live in `span + 1` circular buckets,
 * each a stack (among equal keys the newest comes first); entries are linked through typed arrays, so
 * pushing allocates nothing until the capacity doubles.
 */
export class BucketQueue {
  private readonly heads: Int32Array;
  private values: Int32Array;
  private nexts: Int32Array;
  private free = 0;
  private length = 0;
  /** the smallest key that can still be in the queue: the last popped key (null until the first push) */
  private current: number | null = null;

  constructor(
    private readonly span: number,
    capacity = 1024,
  ) {
    if (!Number.isInteger(span) || span < 1 || span > 1 << 16)
      throw new RangeError(`a bucket queue needs an integer span from 1 to 65536, got ${span}`);
    this.heads = new Int32Array(span + 1).fill(-1);
    this.values = new Int32Array(Math.max(16, capacity));
    this.nexts = new Int32Array(this.values.length);
  }

  get size(): number {
    return this.length;
  }

  clear(): void {
    this.heads.fill(-1);
    this.free = 0;
    this.length = 0;
    this.current = null;
  }

  /** `key` must be an integer within [last popped key, last popped key + span]. */
  push(value: number, key: number): void {
    this.current ??= key;
    if (!Number.isInteger(key) || key < this.current || key > this.current + this.span)
      throw new RangeError(`key ${key} is outside [${this.current}, ${this.current + this.span}]`);
    if (this.free === this.values.length) this.grow();
    const entry = this.free++;
    const bucket = key % (this.span + 1);
    this.values[entry] = value;
    this.nexts[entry] = this.heads[bucket] as number;
    this.heads[bucket] = entry;
    this.length++;
  }

  /** The smallest key; Infinity when empty. */
  peekKey(): number {
    if (this.length === 0 || this.current === null) return Infinity;
    while (this.heads[this.current % (this.span + 1)] === -1) this.current++;
    return this.current;
  }

  /** Remove and return a value with the smallest key; -1 when empty. */
  pop(): number {
    const key = this.peekKey();
    if (key === Infinity) return -1;
    const bucket = key % (this.span + 1);
    const entry = this.heads[bucket] as number;
    this.heads[bucket] = this.nexts[entry] as number;
    this.length--;
    if (this.length === 0) this.free = 0;
    return this.values[entry] as number;
  }

  private grow(): void {
    const values = new Int32Array(this.values.length * 2);
    const nexts = new Int32Array(values.length);
    values.set(this.values);
    nexts.set(this.nexts);
    this.values = values;
    this.nexts = nexts;
  }
}

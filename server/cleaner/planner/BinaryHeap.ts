/**
 * A min-heap of integer values (search states) kept in typed arrays, so a search pushes hundreds of
 * thousands of entries without allocating an object per entry. Ordered by `key`, then by `tie` (smaller
 * first). Duplicates are allowed: the search skips stale entries when it pops them (lazy deletion).
 */
function lessThan(key: number, tie: number, otherKey: number, otherTie: number): boolean {
  return key < otherKey || (key === otherKey && tie < otherTie);
}

export class BinaryHeap {
  private values: Int32Array;
  private keys: Float64Array;
  private ties: Float64Array;
  private length = 0;

  constructor(capacity = 1024) {
    const n = Math.max(16, capacity);
    this.values = new Int32Array(n);
    this.keys = new Float64Array(n);
    this.ties = new Float64Array(n);
  }

  get size(): number {
    return this.length;
  }

  clear(): void {
    this.length = 0;
  }

  push(value: number, key: number, tie = 0): void {
    if (this.length === this.values.length) this.grow();
    let i = this.length++;
    // sift up: move parents down until the new entry's place is found
    while (i > 0) {
      const parent = (i - 1) >> 1;
      if (!lessThan(key, tie, this.keys[parent] as number, this.ties[parent] as number)) break;
      this.move(parent, i);
      i = parent;
    }
    this.values[i] = value;
    this.keys[i] = key;
    this.ties[i] = tie;
  }

  /** The smallest entry's key; Infinity when empty. */
  peekKey(): number {
    return this.length > 0 ? (this.keys[0] as number) : Infinity;
  }

  /** Remove and return the smallest entry's value; -1 when empty. */
  pop(): number {
    if (this.length === 0) return -1;
    const top = this.values[0] as number;
    const last = --this.length;
    if (last > 0) {
      const value = this.values[last] as number;
      const key = this.keys[last] as number;
      const tie = this.ties[last] as number;
      let i = 0;
      // sift down: pull the smaller child up until the last entry fits
      for (;;) {
        const left = 2 * i + 1;
        if (left >= last) break;
        const right = left + 1;
        const child = right < last && this.before(right, left) ? right : left;
        if (!lessThan(this.keys[child] as number, this.ties[child] as number, key, tie)) break;
        this.move(child, i);
        i = child;
      }
      this.values[i] = value;
      this.keys[i] = key;
      this.ties[i] = tie;
    }
    return top;
  }

  private before(a: number, b: number): boolean {
    return lessThan(
      this.keys[a] as number,
      this.ties[a] as number,
      this.keys[b] as number,
      this.ties[b] as number,
    );
  }

  private move(from: number, to: number): void {
    this.values[to] = this.values[from] as number;
    this.keys[to] = this.keys[from] as number;
    this.ties[to] = this.ties[from] as number;
  }

  private grow(): void {
    const n = this.values.length * 2;
    const values = new Int32Array(n);
    const keys = new Float64Array(n);
    const ties = new Float64Array(n);
    values.set(this.values);
    keys.set(this.keys);
    ties.set(this.ties);
    this.values = values;
    this.keys = keys;
    this.ties = ties;
  }
}

import { describe, expect, it } from "vitest";
import { BinaryHeap } from "../../../../../server/cleaner/planner/BinaryHeap.js";
import { BucketQueue } from "../../../../../server/cleaner/planner/BucketQueue.js";
import { seededRandom } from "../../../../helpers/seededRandom.js";

describe("BinaryHeap", () => {
  it("pops 5 000 random entries in key order, growing past its capacity", () => {
    const rnd = seededRandom(1);
    const heap = new BinaryHeap(16);
    const keys = Array.from({ length: 5000 }, () => Math.floor(rnd() * 1000) / 10);
    keys.forEach((k, i) => heap.push(i, k));
    expect(heap.size).toBe(5000);
    const popped: number[] = [];
    while (heap.size > 0) popped.push(keys[heap.pop()]!);
    expect(popped).toEqual([...keys].sort((a, b) => a - b));
    expect(heap.pop()).toBe(-1);
    expect(heap.peekKey()).toBe(Infinity);
  });

  it("breaks ties by the second key, smaller first", () => {
    const heap = new BinaryHeap();
    heap.push(1, 5, 0);
    heap.push(2, 5, -3);
    heap.push(3, 4, 9);
    heap.push(4, 5, -1);
    expect([heap.pop(), heap.pop(), heap.pop(), heap.pop()]).toEqual([3, 2, 4, 1]);
  });
});

describe("BucketQueue", () => {
  it("pops in key order while keys stay within the span of the last popped key (Dijkstra's pattern)", () => {
    const rnd = seededRandom(2);
    const q = new BucketQueue(3, 16);
    q.push(0, 0);
    const popped: number[] = [];
    const keyOf = new Map<number, number>([[0, 0]]);
    let next = 1;
    while (q.size > 0) {
      const key = q.peekKey();
      const v = q.pop();
      expect(keyOf.get(v)).toBe(key);
      popped.push(key);
      for (let i = 0; i < 2 && next < 3000; i++, next++) {
        const k = key + Math.floor(rnd() * 4);
        keyOf.set(next, k);
        q.push(next, k);
      }
    }
    expect(popped).toHaveLength(3000);
    expect(popped).toEqual([...popped].sort((a, b) => a - b));
  });

  it("refuses a key below the last popped one or beyond the span, and non-integers", () => {
    const q = new BucketQueue(2);
    q.push(1, 10);
    expect(q.pop()).toBe(1);
    expect(() => q.push(2, 9)).toThrow(RangeError);
    expect(() => q.push(2, 13)).toThrow(RangeError);
    expect(() => q.push(2, 10.5)).toThrow(RangeError);
    q.push(2, 12);
    expect(q.peekKey()).toBe(12);
    q.clear();
    q.push(3, 0);
    expect(q.pop()).toBe(3);
    expect(() => new BucketQueue(0)).toThrow(RangeError);
  });
});

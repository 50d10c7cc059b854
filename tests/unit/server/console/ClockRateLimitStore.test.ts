import { describe, expect, it } from "vitest";
import { VirtualClock } from "../../../../shared/clock.js";
import { ClockRateLimitStore } from "../../../../server/console/ClockRateLimitStore.js";

const WINDOW = 15 * 60_000;

describe("ClockRateLimitStore", () => {
  it("keeps no window for attempts that were all taken back (successes, refusals before any check)", () => {
    const store = new ClockRateLimitStore(new VirtualClock(0), WINDOW, "user");
    // a flood of random usernames answered 503 (the hashing queue full): counted, then taken back
    for (let i = 0; i < 5000; i++) {
      store.increment(`user:random-${i}`);
      store.decrement(`user:random-${i}`);
    }
    expect(store.size).toBe(0);
    // a failure stays counted for its window; one taken back leaves the others
    store.increment("user:alice");
    store.increment("user:alice");
    store.decrement("user:alice");
    expect(store.get("user:alice")?.totalHits).toBe(1);
    expect(store.size).toBe(1);
  });

  it("evict-oldest: at most maxKeys windows; the window nearest its end is forgotten", () => {
    const clock = new VirtualClock(0);
    const store = new ClockRateLimitStore(clock, WINDOW, "ip", "evict-oldest", 3);
    for (const key of ["a", "b", "c"]) {
      store.increment(key);
      clock.advance(1000);
    }
    expect(store.increment("d").totalHits).toBe(1);
    expect(store.size).toBe(3);
    expect(store.get("a")).toBeUndefined(); // the oldest went
    expect(store.get("b")?.totalHits).toBe(1);
    // expired windows go first: nothing live is forgotten while an expired one is there
    clock.advance(WINDOW - 1500); // b has ended, c and d are live
    store.increment("e");
    expect([store.get("c")?.totalHits, store.get("d")?.totalHits, store.get("e")?.totalHits]).toEqual([
      1, 1, 1,
    ]);
  });

  it("refuse-new: a full store answers a new key as over the limit, until its oldest window ends", () => {
    const clock = new VirtualClock(0);
    const store = new ClockRateLimitStore(clock, WINDOW, "user", "refuse-new", 2);
    store.increment("user:alice");
    clock.advance(60_000);
    store.increment("user:bob");
    const refused = store.increment("user:mallory-1");
    expect(refused.totalHits).toBeGreaterThan(1_000_000);
    expect(store.size).toBe(2);
    expect(store.msLeft("user:mallory-1")).toBe(WINDOW - 60_000); // until alice's window ends
    // the counts that are there go on as before
    expect(store.increment("user:alice").totalHits).toBe(2);
    clock.advance(WINDOW - 60_000); // alice's window is over: room again
    expect(store.increment("user:carol").totalHits).toBe(1);
    expect(store.get("user:bob")?.totalHits).toBe(1);
  });
});

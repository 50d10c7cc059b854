import type { ClientRateLimitInfo, Store } from "express-rate-limit";
import type { Clock } from "../../shared/clock.js";

interface Window {
  hits: number;
  resetAt: number;
}

/**
 * What a full store (`maxKeys` live windows) does with a key it has no window for: `evict-oldest` forgets the
 * window nearest its end, whose key starts over; `refuse-new` answers it as over the limit until a window
 * ends, so nobody can wipe the counters that are there by flooding it with new keys.
 */
export type WhenFull = "evict-oldest" | "refuse-new";

/** how many keys a store keeps by default (login failures: each address may add at most its limit) */
const MAX_KEYS = 10_000;

/**
 * An express-rate-limit store on the injected clock: fixed windows of `windowMs` per key, kept in memory.
 * The library's own MemoryStore reads Date.now() and runs an interval; this one has no timer (expired
 * windows are dropped as keys come back, and swept when the map is full), so tests drive it on a VirtualClock.
 * The library compares `resetTime` with Date.now() (it skips the decrement of an expired window), so
 * `resetTime` is given in Date.now() terms: now plus the time left on the clock.
 *
 * Bounded: a window whose hits are all taken back (successful logins, skipSuccessfulRequests) goes at once,
 * so only failures hold memory, and never more than `maxKeys` windows are kept (`whenFull`). Before, every
 * attempt's username stayed for the whole window, also a refused one's (503: the hashing queue was full),
 * and the map had no size limit at all.
 */
export class ClockRateLimitStore implements Store {
  readonly localKeys = true;
  /** insertion order is age: every window lasts `windowMs`, so the first ends first */
  private readonly windows = new Map<string, Window>();

  constructor(
    private readonly clock: Clock,
    private readonly windowMs: number,
    readonly prefix: string,
    private readonly whenFull: WhenFull = "evict-oldest",
    private readonly maxKeys = MAX_KEYS,
  ) {}

  /** windows kept now (live or not yet swept) */
  get size(): number {
    return this.windows.size;
  }

  get(key: string): ClientRateLimitInfo | undefined {
    const w = this.live(key);
    return w ? { totalHits: w.hits, resetTime: this.resetTime(w) } : undefined;
  }

  increment(key: string): ClientRateLimitInfo {
    let w = this.live(key);
    if (!w) {
      if (this.windows.size >= this.maxKeys) this.sweep();
      if (this.windows.size >= this.maxKeys) {
        const oldest = this.oldest();
        if (this.whenFull === "refuse-new" && oldest)
          return { totalHits: Number.MAX_SAFE_INTEGER, resetTime: this.resetTime(oldest) };
        const [first] = this.windows.keys();
        if (first !== undefined) this.windows.delete(first);
      }
      w = { hits: 0, resetAt: this.clock.now() + this.windowMs };
      this.windows.set(key, w);
    }
    w.hits++;
    return { totalHits: w.hits, resetTime: this.resetTime(w) };
  }

  /** ms until `key`'s window ends on the clock; for a key a full store refuses, until its oldest ends */
  msLeft(key: string): number {
    const w = this.live(key) ?? (this.windows.size >= this.maxKeys ? this.oldest() : undefined);
    return w ? Math.max(0, w.resetAt - this.clock.now()) : 0;
  }

  decrement(key: string): void {
    const w = this.live(key);
    if (!w) return;
    if (w.hits > 1) w.hits--;
    else this.windows.delete(key);
  }

  resetKey(key: string): void {
    this.windows.delete(key);
  }

  resetAll(): void {
    this.windows.clear();
  }

  private resetTime(w: Window): Date {
    return new Date(Date.now() + Math.max(0, w.resetAt - this.clock.now()));
  }

  private live(key: string): Window | undefined {
    const w = this.windows.get(key);
    if (w && w.resetAt <= this.clock.now()) {
      this.windows.delete(key);
      return undefined;
    }
    return w;
  }

  private oldest(): Window | undefined {
    const [first] = this.windows.values();
    return first;
  }

  private sweep(): void {
    const now = this.clock.now();
    for (const [key, w] of this.windows) if (w.resetAt <= now) this.windows.delete(key);
  }
}

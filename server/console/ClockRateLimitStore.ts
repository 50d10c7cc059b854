import type { ClientRateLimitInfo, Store } from "express-rate-limit";
import type { Clock } from "../../shared/clock.js";

interface Window {
  hits: number;
  resetAt: number;
}

/**
 * An express-rate-limit store on the injected clock: fixed windows of `windowMs` per key, kept in memory.
 * The library's own MemoryStore reads Date.now() and runs an interval; this one has no timer (expired
 * windows are dropped as keys come back, and swept when the map grows), so tests drive it on a VirtualClock.
 * The library compares `resetTime` with Date.now() (it skips the decrement of an expired window), so
 * `resetTime` is given in Date.now() terms: now plus the time left on the clock.
 */
export class ClockRateLimitStore implements Store {
  readonly localKeys = true;
  private readonly windows = new Map<string, Window>();

  constructor(
    private readonly clock: Clock,
    private readonly windowMs: number,
    readonly prefix: string,
  ) {}

  get(key: string): ClientRateLimitInfo | undefined {
    const w = this.live(key);
    return w ? { totalHits: w.hits, resetTime: this.resetTime(w) } : undefined;
  }

  increment(key: string): ClientRateLimitInfo {
    let w = this.live(key);
    if (!w) {
      if (this.windows.size >= 10_000) this.sweep();
      w = { hits: 0, resetAt: this.clock.now() + this.windowMs };
      this.windows.set(key, w);
    }
    w.hits++;
    return { totalHits: w.hits, resetTime: this.resetTime(w) };
  }

  /** ms until `key`'s window ends on the clock, 0 when it has none */
  msLeft(key: string): number {
    const w = this.live(key);
    return w ? Math.max(0, w.resetAt - this.clock.now()) : 0;
  }

  decrement(key: string): void {
    const w = this.live(key);
    if (w && w.hits > 0) w.hits--;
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

  private sweep(): void {
    const now = this.clock.now();
    for (const [key, w] of this.windows) if (w.resetAt <= now) this.windows.delete(key);
  }
}

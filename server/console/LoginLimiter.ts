import type { Clock } from "../../shared/clock.js";

export interface LoginLimiterOptions {
  clock: Clock;
  /** failures allowed per key inside the window before logins are refused */
  maxFailures?: number;
  windowMs?: number;
}

/**
 * Counts failed logins per IP and per username (two keys per attempt) in a sliding window. Once a key has
 * too many failures every attempt is refused until the oldest failure leaves the window, whether the
 * username exists or not, so the limiter reveals nothing about which accounts exist.
 */
export class LoginLimiter {
  private readonly failures = new Map<string, number[]>();
  private readonly max: number;
  private readonly windowMs: number;

  constructor(private readonly opts: LoginLimiterOptions) {
    this.max = opts.maxFailures ?? 5;
    this.windowMs = opts.windowMs ?? 15 * 60 * 1000;
  }

  /** ms to wait before another attempt is allowed, 0 when allowed now */
  retryAfterMs(ip: string, username: string): number {
    const now = this.opts.clock.now();
    let wait = 0;
    for (const key of this.keys(ip, username)) {
      const list = this.recent(key, now);
      if (list.length >= this.max) wait = Math.max(wait, (list[0] as number) + this.windowMs - now);
    }
    return wait;
  }

  fail(ip: string, username: string): void {
    const now = this.opts.clock.now();
    for (const key of this.keys(ip, username)) {
      const list = this.recent(key, now);
      list.push(now);
      this.failures.set(key, list);
    }
  }

  succeed(ip: string, username: string): void {
    this.failures.delete(`user:${username}`);
    void ip; // an IP keeps its failures: one good account must not reset guessing at others
  }

  private keys(ip: string, username: string): string[] {
    return [`ip:${ip}`, `user:${username}`];
  }

  private recent(key: string, now: number): number[] {
    const list = (this.failures.get(key) ?? []).filter((t) => t > now - this.windowMs);
    if (list.length === 0) this.failures.delete(key);
    return list;
  }
}

/**
 * Time for every component (ARCHITECTURE.md §6). Nothing reads Date.now() or calls setTimeout directly:
 * `RealClock` (optionally sped up by SIM_SPEED) runs the product, `VirtualClock` runs tests and simulations
 * deterministically and far faster than real time.
 */
export interface Timer {
  cancel(): void;
}

export interface Clock {
  /** milliseconds; epoch-based for RealClock, from `start` for VirtualClock */
  now(): number;
  timeout(ms: number, fn: () => void): Timer;
  interval(ms: number, fn: () => void): Timer;
}

/** Wall-clock time, `speed` times faster than real (SIM_SPEED). */
export class RealClock implements Clock {
  private readonly realStart = Date.now();

  constructor(
    private readonly speed = 1,
    private readonly start = Date.now(),
  ) {
    if (!(speed > 0)) throw new RangeError(`clock speed must be > 0, got ${speed}`);
  }

  now(): number {
    return this.start + (Date.now() - this.realStart) * this.speed;
  }

  timeout(ms: number, fn: () => void): Timer {
    const handle = setTimeout(fn, Math.max(0, ms / this.speed));
    return { cancel: () => clearTimeout(handle) };
  }

  interval(ms: number, fn: () => void): Timer {
    const handle = setInterval(fn, Math.max(1, ms / this.speed));
    return { cancel: () => clearInterval(handle) };
  }
}

interface Scheduled {
  at: number;
  order: number;
  every: number | null;
  fn: () => void;
  cancelled: boolean;
}

/**
 * Simulated time that moves only when told to. Timers due at the same instant fire in the order they were
 * scheduled, so a run is reproducible.
 */
export class VirtualClock implements Clock {
  private t: number;
  private order = 0;
  private queue: Scheduled[] = [];

  constructor(start = 0) {
    this.t = start;
  }

  now(): number {
    return this.t;
  }

  timeout(ms: number, fn: () => void): Timer {
    return this.schedule(Math.max(0, ms), null, fn);
  }

  interval(ms: number, fn: () => void): Timer {
    if (!(ms > 0)) throw new RangeError(`interval must be > 0 ms, got ${ms}`);
    return this.schedule(ms, ms, fn);
  }

  /** when the next live timer is due, or null when none is pending */
  nextAt(): number | null {
    this.queue = this.queue.filter((s) => !s.cancelled);
    let best: Scheduled | undefined;
    for (const s of this.queue) if (!best || this.before(s, best)) best = s;
    return best ? best.at : null;
  }

  pending(): number {
    return this.queue.filter((s) => !s.cancelled).length;
  }

  /** Move time forward by `ms`, firing every timer that falls due on the way, in order. */
  advance(ms: number): void {
    this.advanceTo(this.t + ms);
  }

  advanceTo(target: number): void {
    for (;;) {
      const next = this.popDue(target);
      if (!next) break;
      this.fire(next);
    }
    this.t = Math.max(this.t, target);
  }

  /** Fire only the next due timer (jumping time to it); false when nothing is pending. */
  step(): boolean {
    const at = this.nextAt();
    if (at === null) return false;
    const next = this.popDue(at);
    if (!next) return false;
    this.fire(next);
    return true;
  }

  /** Time jumps to the timer's due time; an interval is queued again (behind the timers due with it). */
  private fire(due: Scheduled): void {
    this.t = Math.max(this.t, due.at);
    if (due.every !== null) {
      due.at += due.every;
      due.order = this.order++;
      this.queue.push(due);
    }
    due.fn();
  }

  private schedule(ms: number, every: number | null, fn: () => void): Timer {
    const s: Scheduled = { at: this.t + ms, order: this.order++, every, fn, cancelled: false };
    this.queue.push(s);
    return {
      cancel: () => {
        s.cancelled = true;
      },
    };
  }

  private before(a: Scheduled, b: Scheduled): boolean {
    return a.at < b.at || (a.at === b.at && a.order < b.order);
  }

  /**
   * Take the earliest live timer due by `limit` off the queue, dropping the cancelled ones on the way: a
   * cancelled timer stayed queued until someone asked nextAt(), so a caller that only advanced (a move
   * timeout set and cancelled each move) grew the queue, and every advance's scan, for ever.
   */
  private popDue(limit: number): Scheduled | undefined {
    let bestIndex = -1;
    let kept = 0;
    for (const s of this.queue) {
      if (s.cancelled) continue;
      this.queue[kept] = s;
      if (s.at <= limit && (bestIndex < 0 || this.before(s, this.queue[bestIndex] as Scheduled)))
        bestIndex = kept;
      kept++;
    }
    this.queue.length = kept;
    if (bestIndex < 0) return undefined;
    const [s] = this.queue.splice(bestIndex, 1);
    return s;
  }
}

import type { VirtualClock } from "../../shared/clock.js";
import type { InFlightCounter } from "../InFlightCounter.js";

export interface RunUntilOptions {
  /** give up after this much sim time (default 120 000 ms) */
  maxSimMs?: number;
  /** what is awaited, for the error message */
  what?: string;
}

export interface VirtualTimeDriverOptions {
  clock: VirtualClock;
  /** the system's count of messages on their way (System.inFlight) */
  inFlight: Pick<InFlightCounter, "activity" | "count">;
  /** event-loop turns with nothing new before the system counts as quiet (default 3) */
  quietTurns?: number;
}

// One event-loop turn: I/O callbacks (sockets, files) of this turn run before it resolves.
const turn = () => new Promise<void>((resolve) => setImmediate(resolve));

/**
 * Moves a whole in-process system through virtual time as fast as the machine allows, and reproducibly:
 * time jumps to the next timer only when the system is quiet, that is when no message is on its way
 * between its components (InFlightCounter) and nothing new happened for a few event-loop turns (work that does
 * not travel as a message, like a reply computed from one). Used by the tests and by `npm run simulate`.
 */
export class VirtualTimeDriver {
  private readonly clock: VirtualClock;
  private readonly inFlight: Pick<InFlightCounter, "activity" | "count">;
  private readonly quietTurns: number;

  constructor(opts: VirtualTimeDriverOptions) {
    this.clock = opts.clock;
    this.inFlight = opts.inFlight;
    this.quietTurns = opts.quietTurns ?? 3;
    if (!Number.isInteger(this.quietTurns) || this.quietTurns < 1)
      throw new RangeError(`quietTurns must be a whole number >= 1, got ${this.quietTurns}`);
  }

  /** Wait (real time, briefly) until no message is on its way between the components. */
  async settle(): Promise<void> {
    let last = this.inFlight.activity();
    let quiet = 0;
    while (quiet < this.quietTurns) {
      await turn();
      const now = this.inFlight.activity();
      if (now === last && this.inFlight.count() === 0) quiet++;
      else {
        quiet = 0;
        last = now;
      }
    }
  }

  /**
   * Advance virtual time timer by timer, settling in between, until `check` holds; throws when it does not
   * within `maxSimMs` of sim time or when no timer is left to wait for.
   */
  async runUntil(check: () => boolean | Promise<boolean>, opts: RunUntilOptions = {}): Promise<void> {
    const maxSimMs = opts.maxSimMs ?? 120_000;
    const deadline = this.clock.now() + maxSimMs;
    for (;;) {
      await this.settle();
      if (await check()) return;
      const next = this.clock.nextAt();
      if (next === null || this.clock.now() >= deadline)
        throw new Error(`${opts.what ?? "condition"} not reached within ${maxSimMs} ms of sim time`);
      this.clock.advanceTo(Math.min(next, deadline));
    }
  }

  /** Advance virtual time by `ms`, settling at every timer on the way. */
  async runFor(ms: number): Promise<void> {
    const end = this.clock.now() + ms;
    await this.runUntil(() => this.clock.now() >= end, { maxSimMs: ms, what: `${ms} ms` });
  }
}

/** The login's hashing queue is full: answer 503 with Retry-After, no hash was computed. */
export class HashQueueFullError extends Error {
  constructor(readonly retryAfterSeconds: number) {
    super("the console is busy checking passwords; retry in a moment");
    this.name = "HashQueueFullError";
  }
}

export interface HashLimiterOptions {
  /** hashes computed at once (each strong scrypt holds ~128 MiB and a core for about a second) */
  maxConcurrent: number;
  /** logins waiting for a slot; past it a login is refused at once */
  maxQueued: number;
  /** what a refused login is told to wait, s */
  retryAfterSeconds: number;
}

/**
 * Bounds the password-hashing work of logins: at most `maxConcurrent` run, at most `maxQueued` wait in
 * order, the rest are refused without any hashing (HashQueueFullError). So a flood of wrong logins costs
 * the server a fixed amount of memory and CPU, whatever its size, and a real login waits behind at most
 * `maxQueued` others instead of all of them. The hash itself stays strong: this limits how many, not how
 * hard.
 */
export class HashLimiter {
  private running = 0;
  private readonly queue: Array<() => void> = [];

  constructor(private readonly opts: HashLimiterOptions) {}

  /** Run `work` (one hash) when a slot is free; rejects with HashQueueFullError when the queue is full. */
  async run<T>(work: () => Promise<T>): Promise<T> {
    if (this.running >= this.opts.maxConcurrent) {
      if (this.queue.length >= this.opts.maxQueued) throw new HashQueueFullError(this.opts.retryAfterSeconds);
      await new Promise<void>((resolve) => this.queue.push(resolve));
    } else this.running++;
    try {
      return await work();
    } finally {
      const next = this.queue.shift();
      if (next)
        next(); // the slot passes on: `running` stays
      else this.running--;
    }
  }

  get stats(): { running: number; queued: number } {
    return { running: this.running, queued: this.queue.length };
  }
}

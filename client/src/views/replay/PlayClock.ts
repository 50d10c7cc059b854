/** The speeds the player offers, slowest first. */
export const SPEEDS = [0.5, 1, 2, 5, 10, 20, 50] as const;
export type Speed = (typeof SPEEDS)[number];
/** At most this much real time is played in one animation frame: a stall or a hidden tab is not played through. */
const MAX_FRAME_MS = 250;

/**
 * The player's playhead: a position on a run's play-time axis (ms of sim time since START), playing or
 * paused, at one of SPEEDS. Pure: the page tells it how much real time passed (`tick`), or the time of each
 * animation frame (`frame`), so a test can drive it without a clock. Reaching the end pauses it there;
 * playing from the end starts over.
 */
export class PlayClock {
  private position = 0;
  private running = false;
  private rate: Speed = 1;
  /** a moment to stop at once when it is reached (the replay's divergence), or null */
  private stopAt: number | null = null;
  /** the real time of the previous animation frame while playing (null: the next frame is the first) */
  private lastFrame: number | null = null;

  constructor(private length: number) {}

  get t(): number {
    return this.position;
  }

  get playing(): boolean {
    return this.running;
  }

  get speed(): Speed {
    return this.rate;
  }

  get duration(): number {
    return this.length;
  }

  setDuration(ms: number): void {
    this.length = Math.max(0, ms);
    this.position = Math.min(this.position, this.length);
  }

  play(): void {
    if (this.position >= this.length) this.position = 0;
    this.running = this.length > 0;
    this.lastFrame = null;
  }

  pause(): void {
    this.running = false;
    this.lastFrame = null;
  }

  toggle(): void {
    if (this.running) this.pause();
    else this.play();
  }

  seek(t: number): void {
    this.position = Math.min(this.length, Math.max(0, Number.isFinite(t) ? t : 0));
  }

  /** Pause once when the playhead first crosses `t` (null: no such moment). */
  pauseAt(t: number | null): void {
    this.stopAt = t;
  }

  setSpeed(speed: Speed): void {
    this.rate = speed;
  }

  /** One step faster (+1) or slower (-1) along SPEEDS; stays at either end. */
  stepSpeed(direction: 1 | -1): Speed {
    const i = SPEEDS.indexOf(this.rate);
    this.rate = SPEEDS[Math.min(SPEEDS.length - 1, Math.max(0, i + direction))] as Speed;
    return this.rate;
  }

  /**
   * An animation frame at real time `now` (ms): a playing clock moves on by the real time since the previous
   * frame; the first frame after play starts moves nothing, so time spent paused (when the page draws no
   * frames at all) is not played. True while it plays: the page needs another frame only then.
   */
  frame(now: number): boolean {
    if (this.running && this.lastFrame !== null)
      this.tick(Math.min(MAX_FRAME_MS, Math.max(0, now - this.lastFrame)));
    this.lastFrame = this.running ? now : null;
    return this.running;
  }

  /** `realMs` of real time passed: a playing clock moves on by realMs × speed. */
  tick(realMs: number): void {
    if (!this.running || !(realMs > 0)) return;
    const next = this.position + realMs * this.rate;
    if (this.stopAt !== null && this.position < this.stopAt && next >= this.stopAt) {
      this.position = this.stopAt;
      this.stopAt = null;
      this.running = false;
      return;
    }
    this.position = Math.min(this.length, next);
    if (this.position >= this.length) this.running = false;
  }
}

/** requestAnimationFrame and cancelAnimationFrame, injected so the loop can be driven by hand in tests. */
export interface FrameScheduler {
  request(callback: () => void): number;
  cancel(handle: number): void;
}

export const browserFrames: FrameScheduler = {
  request: (callback) => requestAnimationFrame(callback),
  cancel: (handle) => cancelAnimationFrame(handle),
};

/**
 * Draws on demand instead of at display rate: a frame is drawn only after something asked for one
 * (`invalidate`: a snapshot, a state, a camera move, a resize) or when the previous frame said it is not
 * finished (`draw` returned true: the robot is still gliding between snapshots, the camera still easing
 * out). Many requests before the next frame draw it once. With nothing changing, no frame is drawn at all,
 * so an idle dashboard or a paused replay costs no CPU or GPU (issue 12, "rendering on a budget"; issue 14).
 * The 3D room and the replay player each run one; the room counts the frames it really renders.
 */
export class RenderLoop {
  private pending: number | null = null;
  private running = false;

  constructor(
    /** draws one frame; returns true while another frame is needed without anything new arriving */
    private readonly draw: () => boolean,
    private readonly frames: FrameScheduler = browserFrames,
  ) {}

  /** True while a frame is scheduled. */
  get busy(): boolean {
    return this.pending !== null;
  }

  start(): void {
    this.running = true;
    this.invalidate();
  }

  stop(): void {
    this.running = false;
    if (this.pending !== null) this.frames.cancel(this.pending);
    this.pending = null;
  }

  /** Something on screen changed: draw once at the next frame. */
  invalidate(): void {
    if (!this.running || this.pending !== null) return;
    this.pending = this.frames.request(this.frame);
  }

  private readonly frame = (): void => {
    this.pending = null;
    if (!this.running) return;
    if (this.draw()) this.invalidate();
  };
}

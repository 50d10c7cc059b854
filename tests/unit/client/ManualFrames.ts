import type { FrameScheduler } from "../../../client/src/room/RenderLoop.js";

/** requestAnimationFrame by hand: `tick()` runs the frames that were asked for, if any. */
export class ManualFrames implements FrameScheduler {
  private queue = new Map<number, () => void>();
  private next = 1;

  request(callback: () => void): number {
    const handle = this.next++;
    this.queue.set(handle, callback);
    return handle;
  }

  cancel(handle: number): void {
    this.queue.delete(handle);
  }

  /** Frames asked for and not yet run. */
  get waiting(): number {
    return this.queue.size;
  }

  tick(): void {
    const due = [...this.queue.values()];
    this.queue.clear();
    for (const callback of due) callback();
  }
}

import { describe, expect, it } from "vitest";
import { RenderLoop } from "../../../../client/src/room/RenderLoop.js";
import { ManualFrames } from "../ManualFrames.js";

/** A loop whose draw says "more" for the next `busyFrames` frames. */
function setup() {
  const frames = new ManualFrames();
  const state = { busyFrames: 0, draws: 0 };
  const loop = new RenderLoop(() => {
    state.draws++;
    if (state.busyFrames === 0) return false;
    state.busyFrames--;
    return true;
  }, frames);
  return { frames, state, loop };
}

describe("RenderLoop", () => {
  it("draws the first frame at start, then nothing while nothing changes", () => {
    const { frames, state, loop } = setup();
    expect(frames.waiting, "nothing asked before start").toBe(0);
    loop.start();
    frames.tick();
    expect(state.draws).toBe(1);
    for (let k = 0; k < 10; k++) frames.tick();
    expect(state.draws, "idle: no frames").toBe(1);
    expect(loop.busy).toBe(false);
  });

  it("many changes before the next frame draw it once", () => {
    const { frames, state, loop } = setup();
    loop.start();
    frames.tick();
    for (let k = 0; k < 5; k++) loop.invalidate();
    expect(frames.waiting).toBe(1);
    expect(loop.busy).toBe(true);
    frames.tick();
    expect(state.draws).toBe(2);
  });

  it("keeps drawing while a frame says it is not finished (gliding, easing), then stops", () => {
    const { frames, state, loop } = setup();
    loop.start();
    frames.tick();
    state.busyFrames = 3;
    loop.invalidate();
    for (let k = 0; k < 10; k++) frames.tick();
    // the frame that asked, three that said "more", and none after the last said "done"
    expect(state.draws).toBe(1 + 1 + 3);
    expect(loop.busy).toBe(false);
  });

  it("a change during a frame asks for the next one", () => {
    const frames = new ManualFrames();
    let draws = 0;
    const loop: RenderLoop = new RenderLoop(() => {
      draws++;
      if (draws === 1) loop.invalidate(); // e.g. the camera's change event fired while drawing
      return false;
    }, frames);
    loop.start();
    frames.tick();
    frames.tick();
    frames.tick();
    expect(draws).toBe(2);
  });

  it("stop cancels the frame asked for and ignores changes until started again", () => {
    const { frames, state, loop } = setup();
    loop.start();
    loop.stop();
    expect(frames.waiting).toBe(0);
    loop.invalidate();
    frames.tick();
    expect(state.draws).toBe(0);
    loop.start();
    frames.tick();
    expect(state.draws).toBe(1);
  });
});

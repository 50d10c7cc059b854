import { describe, expect, it } from "vitest";
import { RenderLoop } from "../../../../client/src/room/RenderLoop.js";
import { PlayClock, SPEEDS } from "../../../../client/src/views/replay/PlayClock.js";
import { ManualFrames } from "../ManualFrames.js";

describe("PlayClock", () => {
  it("moves on by real time × speed only while playing, and pauses at the end", () => {
    const c = new PlayClock(10_000);
    c.tick(1000);
    expect(c.t).toBe(0);
    c.play();
    c.tick(1000);
    expect(c.t).toBe(1000);
    c.setSpeed(5);
    c.tick(1000);
    expect(c.t).toBe(6000);
    c.tick(1000);
    expect(c.t).toBe(10_000);
    expect(c.playing).toBe(false);
    // playing from the end starts over
    c.play();
    expect(c.t).toBe(0);
    expect(c.playing).toBe(true);
  });

  it("seeks within the run only", () => {
    const c = new PlayClock(10_000);
    c.seek(4200);
    expect(c.t).toBe(4200);
    c.seek(-5);
    expect(c.t).toBe(0);
    c.seek(99_999);
    expect(c.t).toBe(10_000);
    c.seek(Number.NaN);
    expect(c.t).toBe(0);
  });

  it("steps the speed along 0.5× to 50× and stays at either end", () => {
    const c = new PlayClock(1);
    expect(SPEEDS[0]).toBe(0.5);
    expect(SPEEDS[SPEEDS.length - 1]).toBe(50);
    expect(c.stepSpeed(-1)).toBe(0.5);
    expect(c.stepSpeed(-1)).toBe(0.5);
    for (let i = 0; i < 10; i++) c.stepSpeed(1);
    expect(c.speed).toBe(50);
  });

  it("pauses once at a divergence, then plays on when asked", () => {
    const c = new PlayClock(10_000);
    c.pauseAt(3000);
    c.setSpeed(2);
    c.play();
    c.tick(1000);
    expect(c.t).toBe(2000);
    c.tick(1000);
    expect(c.t).toBe(3000);
    expect(c.playing).toBe(false);
    c.play();
    c.tick(1000);
    expect(c.t).toBe(5000);
  });

  it("by animation frames: the first after play moves nothing, then real time × speed, at most 250 ms a frame", () => {
    const c = new PlayClock(10_000);
    expect(c.frame(1000), "paused: no frame wanted").toBe(false);
    expect(c.t).toBe(0);
    c.setSpeed(2);
    c.play();
    expect(c.frame(5000), "playing: another frame wanted").toBe(true);
    expect(c.t, "the time before play is not played").toBe(0);
    c.frame(5016);
    expect(c.t).toBe(32);
    c.frame(9000); // a stall of 4 s
    expect(c.t).toBe(32 + 500);
    c.pause();
    expect(c.frame(9016)).toBe(false);
    c.play();
    c.frame(60_000);
    expect(c.t, "time spent paused is not played").toBe(532);
    c.frame(60_100);
    expect(c.t).toBe(732);
  });

  it("by animation frames: reaching the end or a divergence wants no more frames", () => {
    const c = new PlayClock(1000);
    c.pauseAt(400);
    c.play();
    const wanted: boolean[] = [];
    for (let now = 0; now <= 2000; now += 100) wanted.push(c.frame(now));
    expect(c.t).toBe(400);
    expect(wanted.slice(0, 5)).toEqual([true, true, true, true, false]);
    expect(wanted.slice(5).every((w) => !w)).toBe(true);
    c.play();
    for (let now = 3000; c.frame(now); now += 100);
    expect(c.t).toBe(1000);
    expect(c.playing).toBe(false);
  });

  it("drives a render loop that asks for frames only while playing (the player's loop)", () => {
    const frames = new ManualFrames();
    const c = new PlayClock(1000);
    let now = 0;
    let shown = 0;
    const loop = new RenderLoop(() => {
      shown++;
      return c.frame(now);
    }, frames);
    loop.start();
    frames.tick();
    expect(shown, "the first instant is shown once").toBe(1);
    for (let k = 0; k < 5; k++) frames.tick();
    expect(shown, "paused: nothing drawn").toBe(1);
    expect(frames.waiting).toBe(0);
    c.play();
    loop.invalidate();
    while (frames.waiting > 0) {
      now += 100;
      frames.tick();
    }
    // one frame to start at 0, ten of 100 ms to the end, and none after
    expect(shown).toBe(1 + 1 + 10);
    expect(c.t).toBe(1000);
    c.seek(500);
    loop.invalidate();
    frames.tick();
    frames.tick();
    expect(shown, "a seek while paused shows one frame").toBe(13);
  });
});

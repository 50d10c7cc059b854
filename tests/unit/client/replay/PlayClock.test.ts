import { describe, expect, it } from "vitest";
import { PlayClock, SPEEDS } from "../../../../client/src/views/replay/PlayClock.js";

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
});

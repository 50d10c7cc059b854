import { describe, expect, it } from "vitest";
import { shortestTurn, SnapshotInterpolator } from "../../../../client/src/room/SnapshotInterpolator.js";
import type { SimSnapshot } from "../../../../shared/state.js";

const snap = (t: number, x: number, heading = 0, ball = x): SimSnapshot => ({
  t,
  robot: { x, y: 1, heading, moving: true },
  moving: [{ name: "ball", x: ball, y: 2, w: 0.5, h: 0.5 }],
  activeStatics: [],
  sonars: [],
  visited: [],
});

describe("SnapshotInterpolator", () => {
  it("nothing to draw before the first snapshot; the only one as it is", () => {
    const i = new SnapshotInterpolator();
    expect(i.sample(0)).toBeNull();
    i.push(snap(0, 3), 1000);
    expect(i.sample(1000)).toEqual({
      robot: { x: 3, y: 1, heading: 0 },
      moving: [{ name: "ball", x: 3, y: 2, w: 0.5, h: 0.5 }],
    });
  });

  it("draws a little in the past, blending the two snapshots around that instant", () => {
    const i = new SnapshotInterpolator();
    for (let k = 0; k <= 10; k++) i.push(snap(k * 50, k), k * 50); // 1 tile per 50 ms
    const d = i.delayMs;
    expect(d).toBeGreaterThanOrEqual(30);
    expect(d).toBeLessThanOrEqual(200);
    // sampled at local time 525, the view is at 525 - d, between two snapshots: x = (525 - d) / 50
    const s = i.sample(525);
    expect(s?.robot.x).toBeCloseTo((525 - d) / 50);
    expect(s?.moving[0]?.x).toBeCloseTo((525 - d) / 50);
    // past the newest snapshot's time plus the delay: the newest, exactly
    expect(i.sample(500 + d + 1)?.robot.x).toBe(10);
  });

  it("the delay follows the arrival rate: a fast stream lags less, within the bounds", () => {
    const fast = new SnapshotInterpolator();
    const slow = new SnapshotInterpolator();
    for (let k = 0; k < 100; k++) {
      fast.push(snap(k * 10, k), k * 10);
      slow.push(snap(k * 100, k), k * 100);
    }
    expect(fast.delayMs).toBeLessThan(slow.delayMs);
    expect(fast.delayMs).toBe(30);
    expect(slow.delayMs).toBe(200);
  });

  it("turns the short way round through north", () => {
    const i = new SnapshotInterpolator(100, 100);
    i.push(snap(0, 0, 350), 0);
    i.push(snap(50, 0, 10), 100);
    // drawn at 150 - 100 = 50: halfway from 350° to 10° is 360°, not 180°
    expect(i.sample(150)?.robot.heading).toBeCloseTo(360);
    expect(shortestTurn(350, 10)).toBe(20);
    expect(shortestTurn(10, 350)).toBe(-20);
    expect(shortestTurn(0, 180)).toBe(180);
  });

  it("forgets the old run when the simulated time goes back (a restarted sim)", () => {
    const i = new SnapshotInterpolator(100, 100);
    i.push(snap(5000, 9), 0);
    i.push(snap(5050, 9.5), 50);
    i.push(snap(0, 0), 100);
    expect(i.latest()?.t).toBe(0);
    // only the new snapshot is left: drawn as it is, never blended with the old run's 9.5
    expect(i.sample(120)?.robot.x).toBe(0);
  });

  it("is settled (the render loop may stop) once a frame shows the newest snapshot exactly", () => {
    const i = new SnapshotInterpolator(100, 100);
    expect(i.settled(0), "nothing to draw").toBe(true);
    i.push(snap(0, 0), 0);
    expect(i.settled(0), "one snapshot is drawn as it is").toBe(true);
    i.push(snap(50, 1), 50);
    // drawn 100 ms in the past: still blending until the newest arrival is 100 ms old
    expect(i.settled(50)).toBe(false);
    expect(i.settled(149)).toBe(false);
    expect(i.sample(149)?.robot.x).toBeLessThan(1);
    expect(i.settled(150)).toBe(true);
    expect(i.sample(150)?.robot.x).toBe(1);
    // news starts the blending again
    i.push(snap(100, 2), 400);
    expect(i.settled(400)).toBe(false);
  });

  it("jumpTo shows one moment exactly, without blending from what was drawn before (a replay seeking)", () => {
    const i = new SnapshotInterpolator(100, 100);
    for (let k = 0; k < 5; k++) i.push(snap(k * 50, k), k * 50);
    i.jumpTo(snap(90_000, 7, 90), 260);
    expect(i.latest()?.t).toBe(90_000);
    expect(i.settled(260)).toBe(true);
    expect(i.sample(260)?.robot).toEqual({ x: 7, y: 1, heading: 90 });
    // playing on from there blends from the moment jumped to, not from before it
    i.push(snap(90_050, 8, 90), 310);
    const x = i.sample(360)?.robot.x ?? Number.NaN;
    expect(x).toBeGreaterThanOrEqual(7);
    expect(x).toBeLessThanOrEqual(8);
  });
});

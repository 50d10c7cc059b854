import { describe, expect, it } from "vitest";
import { MovingObstacleTrack } from "../../../sim/MovingObstacleTrack.js";

const spec = {
  name: "cat",
  w: 0.5,
  h: 0.5,
  speed: 1,
  path: [
    { x: 0, y: 0 },
    { x: 2, y: 0 },
    { x: 2, y: 1 },
  ],
};

describe("MovingObstacleTrack", () => {
  // 3 tiles each way at 1 tile/s: a 6 s period, ping-pong through every point.
  it.each([
    [0, 0, 0],
    [1000, 1, 0],
    [2000, 2, 0],
    [2500, 2, 0.5],
    [3000, 2, 1],
    [3500, 2, 0.5],
    [4000, 2, 0],
    [5000, 1, 0],
    [6000, 0, 0],
    [7000, 1, 0],
    [6000 * 100 + 2500, 2, 0.5],
  ])("is at the path's point for t = %i ms", (t, x, y) => {
    const box = new MovingObstacleTrack(spec).boxAt(t);
    expect(box.x).toBeCloseTo(x, 9);
    expect(box.y).toBeCloseTo(y, 9);
    expect(box).toMatchObject({ w: 0.5, h: 0.5 });
  });

  it("is a pure function of time, whatever order it is asked in", () => {
    const track = new MovingObstacleTrack(spec);
    const late = track.boxAt(4321);
    track.boxAt(10);
    expect(track.boxAt(4321)).toEqual(late);
    expect(new MovingObstacleTrack(spec).boxAt(4321)).toEqual(late);
  });

  it("stays put when all its points coincide", () => {
    const still = new MovingObstacleTrack({
      ...spec,
      path: [
        { x: 3, y: 3 },
        { x: 3, y: 3 },
      ],
    });
    expect(still.boxAt(12_345)).toEqual({ x: 3, y: 3, w: 0.5, h: 0.5 });
  });
});

import { describe, expect, it } from "vitest";
import {
  FACING_HEADING,
  facingVector,
  headingToRotationY,
  toWorld,
} from "../../../../client/src/room/coords.js";

describe("room coordinates", () => {
  it("scene x → world x, scene y → world z, height → world y", () => {
    const v = toWorld(2.5, 7, 0.3);
    expect([v.x, v.y, v.z]).toEqual([2.5, 0.3, 7]);
    expect(toWorld(1, 2).y).toBe(0);
  });

  it("facings are unit steps in scene coordinates (y down)", () => {
    // (+ 0: the trigonometry gives -0 for some zeros, which is the same step)
    const step = (f: "n" | "e" | "s" | "w") => [facingVector(f).dx + 0, facingVector(f).dy + 0];
    expect(step("n")).toEqual([0, -1]);
    expect(step("e")).toEqual([1, 0]);
    expect(step("s")).toEqual([0, 1]);
    expect(step("w")).toEqual([-1, 0]);
    expect(FACING_HEADING).toEqual({ n: 0, e: 90, s: 180, w: 270 });
  });

  it("a clockwise heading is a negative rotation about world y (a model built facing -z)", () => {
    expect(headingToRotationY(0)).toBe(-0);
    expect(headingToRotationY(90)).toBeCloseTo(-Math.PI / 2);
    expect(headingToRotationY(180)).toBeCloseTo(-Math.PI);
    // facing east after the turn: the model's -z axis rotated by the angle points along +x
    const r = headingToRotationY(90);
    expect(-Math.sin(r)).toBeCloseTo(1);
  });
});

import { describe, expect, it } from "vitest";
import { cameraKeyAction } from "../../../../client/src/room/cameraKeys.js";

describe("cameraKeyAction", () => {
  it.each([
    ["ArrowLeft", false, "pan", { dx: 24, dy: 0 }],
    ["ArrowRight", false, "pan", { dx: -24, dy: 0 }],
    ["ArrowUp", false, "pan", { dx: 0, dy: 24 }],
    ["ArrowDown", false, "pan", { dx: 0, dy: -24 }],
  ] as const)("%s pans the room along with the key", (key, shift, kind, delta) => {
    expect(cameraKeyAction(key, shift)).toEqual({ kind, ...delta });
  });

  it("Shift+arrows orbit: left/right turn about the vertical, up/down tilt", () => {
    const step = Math.PI / 24;
    expect(cameraKeyAction("ArrowLeft", true)).toEqual({ kind: "orbit", left: step, up: 0 });
    expect(cameraKeyAction("ArrowRight", true)).toEqual({ kind: "orbit", left: -step, up: 0 });
    expect(cameraKeyAction("ArrowUp", true)).toEqual({ kind: "orbit", left: 0, up: step });
    expect(cameraKeyAction("ArrowDown", true)).toEqual({ kind: "orbit", left: 0, up: -step });
  });

  it("+ and - zoom in and out by the same factor; 0 and Home reset", () => {
    const zoomIn = cameraKeyAction("+", false);
    const zoomOut = cameraKeyAction("-", false);
    expect(zoomIn?.kind).toBe("zoom");
    expect(cameraKeyAction("=", false), "= is + without Shift").toEqual(zoomIn);
    if (zoomIn?.kind !== "zoom" || zoomOut?.kind !== "zoom") throw new Error("not zoom actions");
    expect(zoomIn.factor).toBeGreaterThan(1);
    expect(zoomIn.factor * zoomOut.factor).toBeCloseTo(1);
    expect(cameraKeyAction("0", false)).toEqual({ kind: "reset" });
    expect(cameraKeyAction("Home", false)).toEqual({ kind: "reset" });
  });

  it("leaves every other key to the page (Tab, Enter, letters, space)", () => {
    for (const key of ["Tab", "Enter", " ", "a", "Escape", "PageDown"])
      expect(cameraKeyAction(key, false), key).toBeNull();
  });
});

import { describe, expect, it } from "vitest";
import { parseSimEvent } from "../../../shared/protocol/frames.js";
import { eventToFrame } from "../../../sim/eventToFrame.js";
import type { SimEvent } from "../../../sim/simTypes.js";

describe("protocol: server frames", () => {
  it.each<[SimEvent, unknown]>([
    [
      { type: "sonar", at: 1, name: "sonar1", distance: 0.5, axis: "y" },
      { type: "sonar-activated", arg: { sonarName: "sonar1", distance: 0.5, axis: "y" } },
    ],
    [
      { type: "sonar", at: 1, name: "sonar2", distance: null, axis: "x" },
      { type: "sonar-deactivated", arg: { sonarName: "sonar2" } },
    ],
    [
      { type: "collision", at: 1, objectName: "table", id: 41, kind: "forward", elapsedMs: 120 },
      { type: "collision", arg: { objectName: "table", id: 41, elapsedMs: 120 } },
    ],
    [
      { type: "collision", at: 1, objectName: "floor-border", kind: "backward", elapsedMs: 0 },
      { type: "collision", arg: { objectName: "floor-border", elapsedMs: 0 } },
    ],
    [
      { type: "moveDone", at: 1, id: 41, kind: "forward", elapsedMs: 500 },
      { type: "move-done", arg: { id: 41, move: "moveForward" } },
    ],
    [
      { type: "moveDone", at: 1, id: 3, kind: "backward", elapsedMs: 120, interrupted: "halt" },
      { type: "move-done", arg: { id: 3, move: "moveBackward", interrupted: "halt", elapsedMs: 120 } },
    ],
    [
      { type: "moveDone", at: 1, kind: "halt", elapsedMs: 0 },
      { type: "move-done", arg: { move: "alarm" } },
    ],
    [
      { type: "ignored", at: 1, id: 9, kind: "turnLeft", reason: "a turn (turnRight) is running" },
      { type: "error", arg: { reason: "turnLeft ignored: a turn (turnRight) is running", id: 9 } },
    ],
  ])("maps %j", (event, frame) => {
    expect(eventToFrame(event)).toEqual(frame);
    expect(parseSimEvent(JSON.parse(JSON.stringify(frame)))).toEqual({ ok: true, value: frame });
  });

  it("reads the 2018 server's frames too", () => {
    const old = { type: "sonar-activated", arg: { sonarName: "sonar-1", distance: -3, axis: "y" } };
    expect(parseSimEvent(old)).toEqual({ ok: true, value: old });
    expect(parseSimEvent({ type: "webpage-ready", arg: {} }).ok).toBe(true);
    expect(parseSimEvent({ type: "collision", arg: { objectName: "wallUp" } }).ok).toBe(true);
  });

  it.each([
    [{ type: "teleport", arg: {} }, /^type: Invalid discriminator value/],
    [{ type: "collision", arg: {} }, /^arg\.objectName: /],
    [{ type: "move-done", arg: { move: "fly" } }, /^arg\.move: /],
    [{ type: "sonar-activated", arg: { sonarName: "sonar1", distance: 1, axis: "z" } }, /^arg\.axis: /],
  ])("refuses %j", (frame, error) => {
    const r = parseSimEvent(frame);
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.error).toMatch(error);
  });
});

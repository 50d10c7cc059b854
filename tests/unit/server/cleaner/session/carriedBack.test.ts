import { describe, expect, it } from "vitest";
import type { Session } from "../../../../../server/cleaner/session/Session.js";
import type { SessionEvent } from "../../../../../server/cleaner/session/SessionEvent.js";
import { step } from "../../../../../server/cleaner/session/step.js";
import { cleaning, ev, ready, ROOM } from "./fixtures.js";
import { roomOf } from "./scriptedRobot.js";

const placed = (room = ROOM, savedMap: string[] | null = null, now = 5000): SessionEvent => ({
  type: "placed",
  room,
  user: "alice",
  now,
  savedMap,
});

describe("the robot carried back (or into another room)", () => {
  const stoppedPartway = (): Session => {
    const stopped = step(cleaning(), ev.stop(400)).session;
    return step(stopped, ev.robot({ type: "moveDone", seq: 0, elapsedMs: 300 }, 410)).session;
  };

  it("is idle on the start pose, nothing part-way, the refusal gone; readings and move numbers go on", () => {
    const before: Session = { ...stoppedPartway(), refusal: { reasons: ["too warm"], at: 450 } };
    expect([before.phase, before.partway]).toEqual(["stopped", 300]);
    const { session, effects } = step(before, placed());
    expect(session).toMatchObject({
      phase: "idle",
      reason: null,
      message: "carried back to the start by alice",
      refusal: null,
      pose: ROOM.robot,
      partway: 0,
      halted: null,
      inFlight: null,
      plan: [],
      moves: 0,
      bumps: 0,
    });
    expect(session.readings).toBe(before.readings);
    expect(session.nextSeq).toBe(before.nextSeq);
    expect(session.map.toRows()).toEqual(["000", "000", "000", "000"]);
    expect(effects).toEqual([
      {
        type: "log",
        level: "info",
        message: "carried back to the start by alice: the robot is on (0,0) facing s",
      },
    ]);
  });

  it("shows the room's saved map (with useMap) before START", () => {
    const { session } = step({ ...ready({ useMap: true }) }, placed(ROOM, ["0x0", "0x0", "000", "000"]));
    expect(session.map.toRows()).toEqual(["0x0", "0x0", "000", "000"]);
  });

  it("takes another room's size, start and end at once", () => {
    const other = { ...roomOf(5, 2, "e"), name: "wide" };
    const { session } = step(ready(), placed(other));
    expect(session.room).toBe(other);
    expect(session.pose).toEqual({ col: 0, row: 0, facing: "e" });
    expect(session.map.toRows()).toEqual(["00000", "00000"]);
    expect(session.message).toBe("switched to room wide by alice");
  });

  it("changes nothing during a run (the shell asks only while idle; a START may have come first)", () => {
    const run = cleaning();
    const { session, effects } = step(run, placed());
    expect(session).toBe(run);
    expect(effects).toMatchObject([{ type: "log", level: "warn" }]);
  });
});

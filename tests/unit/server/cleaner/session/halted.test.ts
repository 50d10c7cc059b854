import { describe, expect, it } from "vitest";
import type { RobotEvent } from "../../../../../shared/messages.js";
import type { Session } from "../../../../../server/cleaner/session/Session.js";
import { step } from "../../../../../server/cleaner/session/step.js";
import { cleaning, ev, feed, movesOf } from "./fixtures.js";

/**
 * A STOP cuts the move in flight short. Its answer says where the robot stopped; dead reckoning follows, so
 * the next run starts from where the robot is, not from where the cut move began. START at 100 sends move 0:
 * w for 500 ms from (0,0) facing s.
 */
describe("a move a stop cut short", () => {
  const stoppedAt = (now: number): Session => step(cleaning(), ev.stop(now)).session;
  const answer = (s: Session, event: RobotEvent, now: number) => step(s, ev.robot(event, now)).session;

  it("leaves the robot part-way into the tile ahead: the next run resumes the move for the rest of its time", () => {
    const stopped = stoppedAt(400);
    expect(stopped.halted?.move).toMatchObject({ seq: 0, move: "w" });
    const settled = answer(stopped, { type: "moveDone", seq: 0, elapsedMs: 300 }, 410);
    expect(settled.pose).toEqual({ col: 0, row: 0, facing: "s" });
    expect(settled.partway).toBe(300);
    expect(settled.halted).toBeNull();
    // sonar1 sees it 1.1 tiles away, not at the start pose's 0.5: only dead reckoning knows where it is
    const inBeam = feed(
      {
        ...settled,
        room: { ...settled.room, startReading: 0.5 },
        settings: { ...settled.settings, startDistance: 2 },
      },
      [ev.sonar("sonar1", 1.1, 900)],
    ).session;
    const again = step(inBeam, ev.start(1000, null, "c3"));
    expect(again.session.phase).toBe("cleaning");
    expect(movesOf(again.effects)).toEqual([{ move: "w", ms: 200, seq: 2 }]);
  });

  it("forgets a part-way move when sonar1 sees the robot on the start pose at START (it was carried back)", () => {
    const settled = answer(stoppedAt(400), { type: "moveDone", seq: 0, elapsedMs: 300 }, 410);
    const turned = {
      ...settled,
      pose: { col: 0, row: 1, facing: "e" as const },
      room: { ...settled.room, startReading: 0.5 },
    };
    const again = step(feed(turned, [ev.sonar("sonar1", 0.5, 900)]).session, ev.start(1000, null, "c3"));
    expect(again.session.partway).toBe(0);
    expect(movesOf(again.effects)).toEqual([{ move: "w", ms: 500, seq: 2 }]);
    expect(again.session.pose).toEqual({ col: 0, row: 0, facing: "s" });
  });

  it("moves the pose on a tile when the move had (nearly) ended", () => {
    const settled = answer(stoppedAt(590), { type: "moveDone", seq: 0, elapsedMs: 490 }, 600);
    expect(settled.pose).toEqual({ col: 0, row: 1, facing: "s" });
    expect(settled.partway).toBe(0);
  });

  it("takes the time since the move was sent from a robot that does not say how far it went", () => {
    const settled = answer(stoppedAt(350), { type: "moveDone", seq: 0 }, 350);
    expect(settled.partway).toBe(250);
  });

  it("turns the pose when a halted turn settled on its new heading, not when it went back", () => {
    const turning: Session = {
      ...cleaning(),
      inFlight: { seq: 0, move: "a", ms: 300, sentAt: 100 },
    };
    const stopped = step(turning, ev.stop(300)).session;
    expect(answer(stopped, { type: "moveDone", seq: 0, elapsedMs: 200 }, 300).pose.facing).toBe("e");
    expect(answer(stopped, { type: "moveDone", seq: 0, elapsedMs: 100 }, 300).pose.facing).toBe("s");
  });

  it("ignores answers about other moves", () => {
    const stopped = stoppedAt(400);
    const other = answer(stopped, { type: "moveDone", seq: 7, elapsedMs: 300 }, 410);
    expect(other.partway).toBe(0);
    expect(other.halted).not.toBeNull();
  });
});

import { describe, expect, it } from "vitest";
import { createSession } from "../../../../../server/cleaner/session/Session.js";
import type { Session } from "../../../../../server/cleaner/session/Session.js";
import type { SessionEvent } from "../../../../../server/cleaner/session/SessionEvent.js";
import { step } from "../../../../../server/cleaner/session/step.js";
import { cleaning, ev, feed, ready, ROOM } from "./fixtures.js";
import { SETTINGS } from "./scriptedRobot.js";

const unchanged: Array<[string, () => Session, SessionEvent]> = [
  ["moveDone for a move that is not in flight", () => cleaning(), ev.done(7, 300)],
  ["a collision for another move", () => cleaning(), ev.hit(3, 300, 100)],
  ["a collision with no move named", () => cleaning(), ev.robot({ type: "collision", object: "cat" }, 300)],
  ["moveDone while idle", () => ready(), ev.done(0, 300)],
  ["a tick while idle", () => ready(), ev.tick(60_000)],
];

describe("events that change nothing", () => {
  it.each(unchanged)("%s", (_name, make, event) => {
    const session = make();
    expect(step(session, event)).toEqual({ session, effects: [] });
  });

  it("a tick while cleaning with nothing due: only the timer asked for again (the tick used it up)", () => {
    const session = cleaning(); // readings of 0, first move sent at 100
    expect(step(session, ev.tick(400))).toEqual({ session, effects: [{ type: "timer", at: 5000 }] });
  });

  const notRunning: Array<[string, () => Session]> = [
    ["idle", () => ready()],
    ["stopped", () => feed(cleaning(), [ev.stop(300)]).session],
    ["done", () => ({ ...ready(), phase: "done" as const })],
  ];
  it.each(notRunning)("STOP while %s: ok, and nothing else", (_name, make) => {
    const session = make();
    const out = step(session, ev.stop(500, "s5"));
    expect(out.effects).toEqual([{ type: "reply", reply: { id: "s5", ok: true } }]);
    expect(out.session).toBe(session);
  });

  it("sensor readings while idle only update the conditions", () => {
    const session = createSession(ROOM, SETTINGS);
    const out = feed(session, [
      ev.temperature(31, 10),
      ev.clock("03:00:00", 20),
      ev.sonar("sonar1", 2, 30),
      ev.sonar("sonar2", null, 40),
    ]);
    expect(out.all).toEqual([]);
    expect(out.session).toEqual({
      ...session,
      readings: {
        temperature: { value: 31, at: 10 },
        clock: { value: "03:00:00", at: 20 },
        sonar1: { value: 2, at: 30 },
        sonar2: { value: null, at: 40 },
      },
    });
  });

  it("a lamp event only records the lamp", () => {
    const session = ready();
    const out = step(session, ev.lamp("on", 10));
    expect(out).toEqual({ session: { ...session, lamp: "on" }, effects: [] });
  });

  it("a connection event while idle only records the link", () => {
    const session = ready();
    expect(step(session, ev.connected(false, 10))).toEqual({
      session: { ...session, robotConnected: false },
      effects: [],
    });
  });
});

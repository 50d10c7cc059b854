import { describe, expect, it } from "vitest";
import type { Session } from "../../../../../server/cleaner/session/Session.js";
import type { SessionEvent } from "../../../../../server/cleaner/session/SessionEvent.js";
import { createSession } from "../../../../../server/cleaner/session/Session.js";
import { step } from "../../../../../server/cleaner/session/step.js";
import { cleaning, ev, feed, movesOf, ready, ROOM, typesOf } from "./fixtures.js";
import { SETTINGS } from "./scriptedRobot.js";

const fresh = () => createSession(ROOM, SETTINGS);

/** name, the session before START (built from events), START's time, the sentence(s) of the refusal */
const refusals: Array<[string, () => Session, number, string | string[]]> = [
  ["already cleaning", () => cleaning(), 200, "already cleaning"],
  [
    "sonar1 never heard",
    () => feed(fresh(), [ev.connected(true, 0), ev.temperature(20, 0), ev.clock("10:00:00", 0)]).session,
    100,
    "the robot is not at the start point: sonar1 does not see it",
  ],
  [
    "sonar1's beam empty",
    () => step(ready(), ev.sonar("sonar1", null, 50)).session,
    100,
    "the robot is not at the start point: sonar1 does not see it",
  ],
  [
    "sonar1 sees the robot too far",
    () => step(ready(), ev.sonar("sonar1", 3.5, 50)).session,
    100,
    "the robot is not at the start point: sonar1 sees it 3.5 tiles away, more than 1",
  ],
  [
    "no thermometer yet",
    () => feed(fresh(), [ev.connected(true, 0), ev.sonar("sonar1", 0.5, 0), ev.clock("10:00:00", 0)]).session,
    100,
    "no reading from the thermometer yet",
  ],
  [
    "too warm",
    () => step(ready(), ev.temperature(27, 50)).session,
    100,
    "temperature 27.0 °C is above the 25.0 °C limit",
  ],
  [
    "no clock yet",
    () => feed(fresh(), [ev.connected(true, 0), ev.sonar("sonar1", 0.5, 0), ev.temperature(20, 0)]).session,
    100,
    "no reading from the clock yet",
  ],
  [
    "too early",
    () => step(ready(), ev.clock("05:30:00", 50)).session,
    100,
    "the time 05:30:00 is outside the 06:00–23:00 window",
  ],
  [
    "the window's end",
    () => step(ready(), ev.clock("23:00:00", 50)).session,
    100,
    "the time 23:00:00 is outside the 06:00–23:00 window",
  ],
  [
    "a silent thermometer",
    () => step(ready(), ev.clock("10:00:05", 6000)).session,
    7000,
    "no reading from the thermometer for 7.0 s",
  ],
  [
    "a silent clock",
    () => step(ready(), ev.temperature(20, 6000)).session,
    7000,
    "no reading from the clock for 7.0 s",
  ],
  [
    "never connected",
    () => feed(fresh(), [ev.sonar("sonar1", 0.5, 0), ev.temperature(20, 0), ev.clock("10:00:00", 0)]).session,
    100,
    "the robot is not connected",
  ],
  ["disconnected", () => step(ready(), ev.connected(false, 50)).session, 100, "the robot is not connected"],
  [
    "several failures: every one is given, in the order of the checks",
    () =>
      feed(ready(), [ev.sonar("sonar1", null, 50), ev.temperature(40, 50), ev.connected(false, 50)]).session,
    100,
    [
      "the robot is not at the start point: sonar1 does not see it",
      "temperature 40.0 °C is above the 25.0 °C limit",
      "the robot is not connected",
    ],
  ],
];

describe("START", () => {
  it.each(refusals)("is refused: %s", (_name, before, now, expected) => {
    const session = before();
    const reasons = typeof expected === "string" ? [expected] : expected;
    const out = step(session, ev.start(now, null, "s9"));
    const reason = reasons.join("; ");
    expect(out.effects[0]).toEqual({ type: "reply", reply: { id: "s9", ok: false, reason } });
    expect(typesOf(out.effects)).toEqual(["reply", "log"]);
    // the last run's phase, reason and message stay: the refusal is beside them
    expect(out.session).toEqual({ ...session, refusal: { reasons, at: now } });
  });

  it("keeps the last run's outcome when a START is refused, and forgets the refusal at the next accepted one", () => {
    const done: Session = { ...ready(), phase: "done", message: "the room is clean", endedAt: 40 };
    const refused = step(step(done, ev.temperature(30, 50)).session, ev.start(100)).session;
    expect([refused.phase, refused.message]).toEqual(["done", "the room is clean"]);
    expect(refused.refusal?.reasons).toEqual(["temperature 30.0 °C is above the 25.0 °C limit"]);
    const accepted = step(step(refused, ev.temperature(20, 150)).session, ev.start(200)).session;
    expect([accepted.phase, accepted.message, accepted.refusal]).toEqual(["cleaning", null, null]);
  });

  it("is accepted when every condition holds: reply, blinker on, the first move", () => {
    const out = step(ready(), ev.start(100));
    expect(typesOf(out.effects)).toEqual(["reply", "blinker", "log", "move", "timer"]);
    expect(out.effects[0]).toEqual({ type: "reply", reply: { id: "c1", ok: true } });
    expect(out.effects[1]).toEqual({ type: "blinker", payload: "on" });
    expect(movesOf(out.effects)).toEqual([{ move: "w", ms: SETTINGS.tileMs, seq: 0 }]);
    const s = out.session;
    expect([s.phase, s.reason, s.message, s.user, s.startedAt, s.moves]).toEqual([
      "cleaning",
      null,
      null,
      "alice",
      100,
      1,
    ]);
    expect(s.map.get(ROOM.robot)).toBe("1");
    expect(s.pose).toEqual(ROOM.robot);
  });

  it("accepts a window that wraps midnight", () => {
    const night = { window: { from: "22:00", to: "06:00" } };
    expect(step(step(ready(night), ev.clock("23:30:00", 50)).session, ev.start(100)).session.phase).toBe(
      "cleaning",
    );
    expect(step(step(ready(night), ev.clock("05:59:59", 50)).session, ev.start(100)).session.phase).toBe(
      "cleaning",
    );
    expect(step(ready(night), ev.start(100)).session.refusal?.reasons).toEqual([
      "the time 10:00:00 is outside the 22:00–06:00 window",
    ]);
  });

  it("starts from the saved map when useMap is on, and ignores one that does not fit the room", () => {
    const saved = ["0x0", "0x0", "000", "000"];
    const withMap = step(ready({ useMap: true }), ev.start(100, saved));
    expect(withMap.session.map.toRows()).toEqual(["1x0", "0x0", "000", "000"]);
    const notUsed = step(ready({ useMap: false }), ev.start(100, saved));
    expect(notUsed.session.map.toRows()).toEqual(["100", "000", "000", "000"]);
    const wrongSize = step(ready({ useMap: true }), ev.start(100, ["00", "00"]));
    expect(wrongSize.session.map.toRows()).toEqual(["100", "000", "000", "000"]);
    expect(wrongSize.effects).toContainEqual({
      type: "log",
      level: "warn",
      message: "the saved map is not used: it is 2×2, the room is 3×4",
    });
  });

  it("refuses settings that make no sense", () => {
    expect(() => createSession(ROOM, { ...SETTINGS, window: { from: "6am", to: "23:00" } })).toThrow(
      RangeError,
    );
    expect(() => createSession(ROOM, { ...SETTINGS, tileMs: 0 })).toThrow(/tileMs/);
    expect(() => createSession({ ...ROOM, end: { col: 9, row: 9 } }, SETTINGS)).toThrow(/end/);
  });

  it("keeps refusing without side effects however often it is pressed", () => {
    const events: SessionEvent[] = [ev.temperature(30, 50), ev.start(100), ev.start(200), ev.start(300)];
    const out = feed(ready(), events);
    expect(out.session.phase).toBe("idle");
    expect(out.all.filter((e) => e.type === "move" || e.type === "blinker")).toEqual([]);
  });
});

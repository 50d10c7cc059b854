import { describe, expect, it } from "vitest";
import type { StopReason } from "../../../../../shared/messages.js";
import type { Session } from "../../../../../server/cleaner/session/Session.js";
import type { SessionEvent } from "../../../../../server/cleaner/session/SessionEvent.js";
import { step } from "../../../../../server/cleaner/session/step.js";
import { cleaning, ev, feed, movesOf } from "./fixtures.js";

/** START at 100 sends move 0 (w, 500 ms); the robot never answers it in these tests. */
const causes: Array<[string, SessionEvent[], StopReason, string]> = [
  ["STOP from the console", [ev.stop(300)], "user", "stopped by bob"],
  [
    "the temperature rises",
    [ev.temperature(26.1, 300)],
    "temperature",
    "temperature 26.1 °C rose above the 25.0 °C limit",
  ],
  [
    "the clock leaves the window",
    [ev.clock("23:00:05", 300)],
    "time",
    "the time 23:00:05 left the 06:00–23:00 window",
  ],
  [
    "the thermometer goes silent",
    [ev.clock("10:00:04", 4000), ev.tick(5250)],
    "sensor-timeout",
    "no reading from the thermometer for 5.3 s",
  ],
  [
    "the clock goes silent",
    [ev.temperature(20, 4000), ev.tick(5500)],
    "sensor-timeout",
    "no reading from the clock for 5.5 s",
  ],
  ["the robot disconnects", [ev.connected(false, 300)], "robot-lost", "the robot disconnected"],
  [
    "a move never finishes",
    [ev.temperature(20, 5000), ev.clock("10:00:05", 5000), ev.tick(5601)],
    "robot-lost",
    "the robot did not finish move 0 (w) within 5.5 s",
  ],
];

describe("a running session stops", () => {
  it.each(causes)("when %s", (_name, events, reason, message) => {
    const out = feed(cleaning(), events);
    const s = out.session;
    expect([s.phase, s.reason, s.message]).toEqual(["stopped", reason, message]);
    expect(movesOf(out.effects)).toEqual([{ move: "h", ms: 0, seq: 1 }]);
    expect(out.effects).toContainEqual({ type: "blinker", payload: "off" });
    expect(out.effects.some((e) => e.type === "saveMap")).toBe(false);
    const replies = out.effects.filter((e) => e.type === "reply");
    expect(replies).toEqual(reason === "user" ? [{ type: "reply", reply: { id: "c2", ok: true } }] : []);
    expect(s.endedAt).toBe(events.at(-1)!.now);
    expect(s.inFlight).toBeNull();
    // the answer to the move the stop cut short only says where the robot stopped (here: the move had
    // ended, a tile on); it sends nothing, and a second answer changes nothing
    const settled = step(s, ev.done(0, 9000));
    expect(settled.effects).toEqual([]);
    expect(settled.session).toEqual({ ...s, halted: null, pose: { col: 0, row: 1, facing: "s" } });
    expect(step(settled.session, ev.done(0, 9100))).toEqual({ session: settled.session, effects: [] });
  });

  it("keeps running while the readings stay fresh and inside the limits", () => {
    const out = feed(cleaning(), [ev.temperature(25, 300), ev.clock("22:59:59", 300), ev.tick(5000)]);
    expect(out.session.phase).toBe("cleaning");
    expect(out.all.filter((e) => e.type !== "timer")).toEqual([]);
    // each reading moved its deadline: the timer is due when the readings of 300 turn stale
    expect(out.effects).toEqual([{ type: "timer", at: 5300 }]);
  });

  it("also stops while returning to the end-point", () => {
    let s: Session = cleaning();
    s = { ...s, phase: "returning" };
    const out = step(s, ev.stop(300));
    expect(out.session.phase).toBe("stopped");
    expect(out.session.reason).toBe("user");
  });

  it("does not stop before it started: sensor values outside the limits only update the conditions", () => {
    const out = feed(cleaning(), [ev.stop(200)]);
    const idleAgain = feed(out.session, [
      ev.temperature(40, 300),
      ev.clock("02:00:00", 300),
      ev.tick(60_000),
    ]);
    expect(idleAgain.all).toEqual([]);
    expect(idleAgain.session.readings.temperature).toEqual({ value: 40, at: 300 });
    expect(idleAgain.session.reason).toBe("user");
  });

  it("does not count the halt among the run's moves (a recording's figures do not either)", () => {
    const before = cleaning();
    const out = feed(before, [ev.stop(300)]);
    expect(movesOf(out.effects).map((m) => m.move)).toEqual(["h"]);
    expect(out.session.moves).toBe(before.moves);
  });
});

import { describe, expect, it } from "vitest";
import { RobotStateSchema } from "../../../../../shared/state.js";
import { TileMap } from "../../../../../server/cleaner/planner/TileMap.js";
import { createSession } from "../../../../../server/cleaner/session/Session.js";
import { toRobotState } from "../../../../../server/cleaner/session/toRobotState.js";
import { cleaning, ev, feed, ready, ROOM } from "./fixtures.js";
import { runScripted, roomOf, SETTINGS } from "./scriptedRobot.js";

describe("toRobotState", () => {
  it("describes a fresh session: idle, nothing heard yet, lamp unknown", () => {
    const state = toRobotState(createSession(ROOM, SETTINGS), "ddr", 42);
    expect(RobotStateSchema.parse(state)).toEqual(state);
    expect(state).toMatchObject({
      robot: "ddr",
      room: ROOM.name,
      phase: "idle",
      reason: null,
      message: null,
      pose: ROOM.robot,
      map: ["000", "000", "000", "000"],
      progress: 0,
      plan: [],
      start: ROOM.start,
      end: ROOM.end,
      lamp: "unknown",
      robotConnected: false,
      moves: 0,
      bumps: 0,
      user: null,
      startedAt: null,
      endedAt: null,
      ts: 42,
    });
    expect(state.conditions).toEqual({
      temperature: null,
      clock: null,
      maxTemperature: 25,
      window: { from: "06:00", to: "23:00" },
      temperatureOk: false,
      timeOk: false,
      sonar1: null,
      sonar2: null,
    });
  });

  it("shows the conditions as they were last read", () => {
    const s = feed(createSession(ROOM, SETTINGS), [
      ev.temperature(26, 1),
      ev.clock("12:00:00", 1),
      ev.sonar("sonar1", 0.5, 1),
      ev.sonar("sonar2", null, 1),
      ev.lamp("off", 1),
    ]).session;
    const state = toRobotState(s, "ddr", 2);
    expect(state.conditions).toMatchObject({
      temperature: 26,
      clock: "12:00:00",
      temperatureOk: false,
      timeOk: true,
    });
    expect([state.conditions.sonar1, state.conditions.sonar2, state.lamp]).toEqual([0.5, null, "off"]);
  });

  it("shows the run: the plan ahead, the map, progress over the tiles known to be reachable", () => {
    const s = cleaning();
    const state = toRobotState(s, "ddr", 200);
    expect(state).toMatchObject({
      phase: "cleaning",
      user: "alice",
      startedAt: 100,
      moves: 1,
      robotConnected: true,
    });
    expect(state.plan).toEqual([{ col: 0, row: 1 }]);
    expect(state.map[0]).toBe("100");
    expect(state.progress).toBeCloseTo(1 / 12);
    // a wall cuts the room in half: only the robot's half counts
    const walled = { ...s, map: TileMap.fromRows(["1x0", "1x0", "0x0", "0x0"]) };
    expect(toRobotState(walled, "ddr", 200).progress).toBeCloseTo(2 / 4);
  });

  it("counts the part of the map the robot stands in, wherever it stands on one map (kept per map)", () => {
    const s = cleaning();
    const map = TileMap.fromRows(["1x0", "1x0", "0x0", "0x0"]);
    const at = (col: number, row: number) =>
      toRobotState({ ...s, map, pose: { col, row, facing: "s" } }, "ddr", 200).progress;
    expect(at(0, 0)).toBeCloseTo(2 / 4);
    expect(at(0, 3)).toBeCloseTo(2 / 4);
    expect(at(2, 1)).toBe(0); // the other half: nothing cleaned there
    // standing on the wall (a carry-back can put it anywhere) joins both halves through it
    expect(at(1, 0)).toBeCloseTo(2 / 8);
    expect(at(0, 1)).toBeCloseTo(2 / 4);
  });

  it("reports 1 when done", () => {
    const r = runScripted({ room: roomOf(3, 2), world: ["...", "..."] });
    const state = toRobotState(r.session, "ddr", 1);
    expect(RobotStateSchema.parse(state)).toEqual(state);
    expect([state.phase, state.progress, state.map]).toEqual(["done", 1, ["111", "111"]]);
    expect(state.endedAt).not.toBeNull();
  });

  it("says every reason a START would be refused now (startBlockers), none when it would be accepted", () => {
    expect(toRobotState(ready(), "ddr", 1).startBlockers).toEqual([]);
    const hot = feed(ready(), [ev.temperature(40, 1), ev.sonar("sonar1", null, 1)]).session;
    expect(toRobotState(hot, "ddr", 2).startBlockers).toEqual([
      "the robot is not at the start point: sonar1 does not see it",
      "temperature 40.0 °C is above the 25.0 °C limit",
    ]);
    expect(toRobotState(cleaning(), "ddr", 200).startBlockers).toEqual(["already cleaning"]);
  });
});

import { describe, expect, it } from "vitest";
import type { RobotState } from "../../../../shared/state.js";
import { commandAvailability } from "../../../../client/src/views/commandAvailability.js";

const ONLINE = { online: true, at: 1 };
const PRESENT = { cleaner: ONLINE, blinker: ONLINE, robot: ONLINE, sim: ONLINE };

function state(over: Partial<RobotState> = {}): RobotState {
  return {
    robot: "ddr",
    room: "fixed-8x8",
    phase: "idle",
    reason: null,
    message: null,
    refusal: null,
    startBlockers: [],
    pose: { col: 0, row: 0, facing: "s" },
    map: ["00", "00"],
    progress: 0,
    plan: [],
    start: { col: 0, row: 0 },
    end: { col: 1, row: 1 },
    conditions: {
      temperature: 21,
      clock: "10:00:00",
      maxTemperature: 25,
      window: { from: "06:00", to: "23:00" },
      temperatureOk: true,
      timeOk: true,
      sonar1: 0.5,
      sonar2: null,
    },
    lamp: "off",
    robotConnected: true,
    moves: 0,
    bumps: 0,
    user: null,
    startedAt: null,
    endedAt: null,
    ts: 1,
    ...over,
  };
}

describe("commandAvailability", () => {
  it("idle on the start point: START and carry back, nothing to STOP", () => {
    const can = commandAvailability(state(), PRESENT);
    expect(can.start).toEqual({ enabled: true, why: [] });
    expect(can.stop).toEqual({ enabled: false, why: ["nothing to stop: the robot is not cleaning"] });
    expect(can.carryBack).toEqual({ enabled: true, why: [] });
  });

  it("gives every reason the cleaner says START would be refused for", () => {
    const why = [
      "the robot is not at the start point: sonar1 does not see it",
      "temperature 40.0 °C is above the 25.0 °C limit",
    ];
    const can = commandAvailability(state({ phase: "done", startBlockers: why }), PRESENT);
    expect(can.start).toEqual({ enabled: false, why });
    expect(can.carryBack.enabled).toBe(true);
  });

  it("while cleaning: only STOP; carry back waits for the run to end", () => {
    const can = commandAvailability(
      state({ phase: "returning", startBlockers: ["already cleaning"] }),
      PRESENT,
    );
    expect(can.start).toEqual({ enabled: false, why: ["already cleaning"] });
    expect(can.stop).toEqual({ enabled: true, why: [] });
    expect(can.carryBack).toEqual({ enabled: false, why: ["not while cleaning: STOP first"] });
  });

  it("a cleaner offline answers nothing; a robot without a sim is carried by hand", () => {
    const offline = commandAvailability(state({ phase: "cleaning", startBlockers: ["already cleaning"] }), {
      ...PRESENT,
      cleaner: { online: false, at: 2 },
    });
    expect(offline.start.why).toEqual(["the cleaner is offline", "already cleaning"]);
    expect(offline.stop).toEqual({ enabled: false, why: ["the cleaner is offline"] });
    const physical = commandAvailability(state(), { cleaner: ONLINE, blinker: ONLINE, robot: ONLINE });
    expect(physical.carryBack).toEqual({
      enabled: false,
      why: ["this robot has no simulated room: carry it to the start point by hand"],
    });
    const simDown = commandAvailability(state(), { ...PRESENT, sim: { online: false, at: 3 } });
    expect(simDown.carryBack.why).toEqual(["the simulated room is offline"]);
  });

  it("before any state nothing can be sent; a state of an older cleaner leaves START to the cleaner", () => {
    const none = commandAvailability(null, PRESENT);
    expect([none.start.enabled, none.stop.enabled, none.carryBack.enabled]).toEqual([false, false, false]);
    expect(none.start.why).toEqual(["no state from the robot yet"]);
    const { startBlockers: _unused, ...older } = state();
    expect(commandAvailability(older, PRESENT).start).toEqual({ enabled: true, why: [] });
  });
});

import { describe, expect, it } from "vitest";
import {
  mapChangesDrawing,
  snapshotChangesDrawing,
  stateChangesDrawing,
} from "../../../../client/src/room/drawnChange.js";
import type { RobotState, SimSnapshot } from "../../../../shared/state.js";

const snapshot: SimSnapshot = {
  t: 1000,
  robot: { x: 1.5, y: 2.5, heading: 90, moving: false },
  moving: [{ name: "ball", x: 3, y: 4, w: 0.6, h: 0.6 }],
  activeStatics: ["sofa"],
  sonars: [
    { name: "sonar1", distance: 1.2 },
    { name: "sonar2", distance: null },
  ],
  visited: ["10", "00"],
};

const state = {
  room: "r",
  phase: "idle",
  pose: { col: 1, row: 2, facing: "e" },
  plan: [{ col: 2, row: 2 }],
  start: { col: 0, row: 0 },
  end: { col: 1, row: 1 },
  map: ["10", "0x"],
  lamp: "off",
  startedAt: null,
  ts: 5,
} as unknown as RobotState;

describe("snapshotChangesDrawing", () => {
  it("the first snapshot changes the drawing; the same again (a later time, a new distance) does not", () => {
    expect(snapshotChangesDrawing(null, snapshot)).toBe(true);
    const later = structuredClone(snapshot);
    later.t = 9000;
    later.visited = ["11", "11"]; // not drawn: the floor shows the cleaner's map
    (later.sonars[0] as { distance: number | null }).distance = 2.5; // still lit
    expect(snapshotChangesDrawing(snapshot, later)).toBe(false);
  });

  it.each<[string, (s: SimSnapshot) => void]>([
    ["the robot moves", (s) => (s.robot.x += 0.01)],
    ["the robot turns", (s) => (s.robot.heading = 91)],
    ["the ball rolls", (s) => ((s.moving[0] as { y: number }).y = 4.2)],
    ["the ball goes", (s) => (s.moving = [])],
    ["a piece of furniture appears", (s) => s.activeStatics.push("box")],
    ["a beam goes dark", (s) => ((s.sonars[0] as { distance: number | null }).distance = null)],
  ])("%s: a frame is needed", (_, edit) => {
    const next = structuredClone(snapshot);
    edit(next);
    expect(snapshotChangesDrawing(snapshot, next)).toBe(true);
  });
});

describe("stateChangesDrawing", () => {
  it("a state re-published with only its clock or figures changed costs no frame", () => {
    expect(stateChangesDrawing(null, state)).toBe(true);
    const again = { ...structuredClone(state), ts: 99, moves: 3, phase: "stopped" } as RobotState;
    expect(stateChangesDrawing(state, again)).toBe(false);
  });

  it.each<[string, (s: RobotState) => void]>([
    ["a tile is cleaned", (s) => (s.map = ["11", "0x"])],
    ["the lamp lights", (s) => (s.lamp = "on")],
    ["the plan changes", (s) => (s.plan = [{ col: 1, row: 1 }])],
    ["the believed pose turns", (s) => (s.pose = { ...s.pose, facing: "s" })],
    ["a run starts", (s) => (s.startedAt = 123)],
  ])("%s: a frame is needed", (_, edit) => {
    const next = structuredClone(state);
    edit(next);
    expect(stateChangesDrawing(state, next)).toBe(true);
  });
});

describe("mapChangesDrawing", () => {
  it("a state with only its clock, figures, phase or lamp changed does not redraw the 2D map", () => {
    expect(mapChangesDrawing(null, state)).toBe(true);
    const again = { ...structuredClone(state), ts: 99, moves: 3, phase: "stopped", lamp: "on" } as RobotState;
    expect(mapChangesDrawing(state, again)).toBe(false);
  });

  it.each<[string, (s: RobotState) => void]>([
    ["a tile is cleaned", (s) => (s.map = ["11", "0x"])],
    ["the plan changes", (s) => (s.plan = [{ col: 1, row: 1 }])],
    ["the believed pose moves", (s) => (s.pose = { ...s.pose, col: 0 })],
    ["the believed pose turns", (s) => (s.pose = { ...s.pose, facing: "s" })],
    ["the end-point moves", (s) => (s.end = { col: 0, row: 1 })],
    ["another room", (s) => (s.room = "other")],
  ])("%s: the map is drawn again", (_, edit) => {
    const next = structuredClone(state);
    edit(next);
    expect(mapChangesDrawing(state, next)).toBe(true);
  });
});

import { describe, expect, it } from "vitest";
import {
  blankRoom,
  edit,
  openEditor,
  problemItem,
  redo,
  undo,
  type EditCommand,
  type EditorState,
} from "../../../../../client/src/views/rooms/roomEditorModel.js";
import { checkRoom, RoomError } from "../../../../../server/rooms/RoomLibrary.js";
import { defaultSonars } from "../../../../../shared/scene.js";

const run = (state: EditorState, ...cmds: EditCommand[]) => cmds.reduce(edit, state);
const fresh = () => openEditor(blankRoom("my-room"));
const furniture = { kind: "static", index: 0 } as const;
const mover = { kind: "moving", index: 0 } as const;

/** What the server answers a save of this scene with: null when it would save it. */
function serverSays(state: EditorState): string | null {
  try {
    checkRoom(state.scene);
    return null;
  } catch (err) {
    if (err instanceof RoomError) return err.message;
    throw err;
  }
}

describe("the room editor's model", () => {
  it("starts as a 6×6 room with the default sonars, which the server would save", () => {
    const s = fresh();
    expect(s.scene.sonars).toEqual(defaultSonars(6, 6));
    expect(s.problem).toBeNull();
    expect(serverSays(s)).toBeNull();
  });

  it("adds furniture, drags it (snapped, or free with Alt) and keeps it inside the room", () => {
    let s = run(fresh(), { type: "addFurniture" });
    expect(s.selected).toEqual(furniture);
    expect(s.scene.staticObstacles).toEqual([{ name: "furniture 1", x: 2, y: 2, w: 1, h: 1 }]);
    s = run(s, { type: "moveTo", ref: furniture, x: 3.4, y: 0.6, free: false });
    expect(s.scene.staticObstacles[0]).toMatchObject({ x: 3, y: 1 });
    s = run(s, { type: "moveTo", ref: furniture, x: 3.456, y: 0.6, free: true });
    expect(s.scene.staticObstacles[0]).toMatchObject({ x: 3.46, y: 0.6 });
    s = run(s, { type: "moveTo", ref: furniture, x: 40, y: -3, free: false });
    expect(s.scene.staticObstacles[0]).toMatchObject({ x: 5, y: 0 });
  });

  it("resizes with fractional sizes, renames, and removes", () => {
    let s = run(
      fresh(),
      { type: "addFurniture" },
      { type: "resizeBy", ref: furniture, dw: 1, dh: 0 },
      { type: "resizeBy", ref: furniture, dw: 0.5, dh: -0.5 },
      { type: "setName", ref: furniture, name: "sofa" },
    );
    expect(s.scene.staticObstacles).toEqual([{ name: "sofa", x: 2, y: 2, w: 2.5, h: 0.5 }]);
    s = run(s, { type: "remove", ref: furniture });
    expect(s.scene.staticObstacles).toEqual([]);
    expect(s.selected).toBeNull();
  });

  it("one drag is one undo step; undo and redo walk the edits back and forth", () => {
    let s = run(fresh(), { type: "addFurniture" });
    for (let x = 2; x <= 4; x++)
      s = edit(s, { type: "moveTo", ref: furniture, x, y: 2, free: false, gesture: 7 });
    s = edit(s, { type: "moveTo", ref: furniture, x: 4, y: 4, free: false, gesture: 8 });
    expect(s.past).toHaveLength(3); // added, dragged, dragged again
    s = undo(s);
    expect(s.scene.staticObstacles[0]).toMatchObject({ x: 4, y: 2 });
    s = undo(s);
    expect(s.scene.staticObstacles[0]).toMatchObject({ x: 2, y: 2 });
    s = redo(s);
    expect(s.scene.staticObstacles[0]).toMatchObject({ x: 4, y: 2 });
    s = undo(undo(s));
    expect(s.scene.staticObstacles).toEqual([]);
    expect(s.selected).toBeNull(); // the furniture it pointed at is gone
    expect(undo(s)).toBe(s);
    s = run(redo(s), { type: "addMoving" });
    expect(s.future).toEqual([]); // a new edit drops what could be redone
  });

  it("a selection or an edit that changes nothing is no undo step", () => {
    let s = run(fresh(), { type: "addFurniture" });
    s = run(s, { type: "select", ref: null }, { type: "moveTo", ref: furniture, x: 2, y: 2, free: false });
    expect(s.past).toHaveLength(1);
  });

  it("a moving obstacle: its path moves with it, gets waypoints, a speed; a path keeps two points", () => {
    let s = run(fresh(), { type: "addMoving" }, { type: "addWaypoint", index: 0 });
    const o = s.scene.movingObstacles[0];
    expect(o?.path).toHaveLength(3);
    expect(s.selected).toEqual({ kind: "waypoint", index: 0, point: 2 });
    s = run(s, { type: "moveBy", ref: mover, dx: -1, dy: 0 }, { type: "setSpeed", index: 0, speed: 1.5 });
    const moved = s.scene.movingObstacles[0];
    expect(moved?.speed).toBe(1.5);
    expect(moved?.path.map((p) => p.x)).toEqual(o?.path.map((p) => Math.round((p.x - 1) * 100) / 100));
    s = run(
      s,
      { type: "remove", ref: { kind: "waypoint", index: 0, point: 2 } },
      { type: "remove", ref: { kind: "waypoint", index: 0, point: 1 } },
    );
    expect(s.scene.movingObstacles[0]?.path).toHaveLength(2);
    expect(serverSays(s)).toBeNull();
  });

  it("a timed obstacle may stand on the start tile; a permanent one may not (the server's words)", () => {
    let s = run(
      fresh(),
      { type: "addFurniture" },
      { type: "moveTo", ref: furniture, x: 0, y: 0, free: false },
    );
    expect(s.problem).toBe("staticObstacles[0]: must not cover the robot's starting tile");
    expect(problemItem(s.problem)).toEqual(furniture);
    s = run(s, { type: "setActive", index: 0, activeMs: [0, 5000] });
    expect(s.scene.staticObstacles[0]?.activeMs).toEqual([0, 5000]);
    expect(s.problem).toBeNull();
  });

  it("says, as the server does, when the end cannot be reached, two names are the same, or a box is outside", () => {
    const cases: Array<[string, EditCommand[], RegExp]> = [
      [
        "a wall across the room",
        [
          { type: "addFurniture" },
          { type: "moveTo", ref: furniture, x: 0, y: 3, free: false },
          { type: "resizeTo", ref: furniture, w: 6, h: 1, free: false },
        ],
        /^end: the end-point \(5,5\) cannot be reached from the start$/,
      ],
      [
        "two sofas",
        [
          { type: "addFurniture" },
          { type: "setName", ref: furniture, name: "sofa" },
          { type: "addMoving" },
          { type: "setName", ref: mover, name: "sofa" },
        ],
        /^movingObstacles\[0\]\.name: "sofa" is already the name of staticObstacles\[0\]$/,
      ],
      [
        "a room shrunk under the furniture",
        [
          { type: "addFurniture" },
          { type: "moveTo", ref: furniture, x: 4, y: 1, free: false },
          { type: "resizeRoom", cols: 4, rows: 6 },
        ],
        /^staticObstacles\[0\]: must lie inside the 4×6 room$/,
      ],
    ];
    for (const [what, cmds, words] of cases) {
      const s = run(fresh(), ...cmds);
      expect(s.problem, what).toMatch(words);
      expect(serverSays(s), what).toBe(`scene: ${s.problem}`);
    }
  });

  it("the start tile moves the robot and the start, sonar1 follows to the nearest wall; the end takes sonar2", () => {
    let s = run(
      fresh(),
      { type: "moveTo", ref: { kind: "robot" }, x: 5, y: 2, free: false },
      { type: "setFacing", ref: { kind: "robot" }, facing: "w" },
    );
    expect(s.scene.robot).toEqual({ col: 5, row: 2, facing: "w" });
    expect(s.scene.start).toEqual({ col: 5, row: 2 });
    expect(s.scene.sonars[0]).toEqual({ name: "sonar1", x: 6, y: 2.5, facing: "w" });
    s = run(s, { type: "moveTo", ref: { kind: "end" }, x: 0, y: 5, free: false });
    expect(s.scene.sonars[1]).toEqual({ name: "sonar2", x: 0.5, y: 6, facing: "n" });
    s = run(s, { type: "moveTo", ref: { kind: "sonar", name: "sonar2" }, x: 0.26, y: 5.3, free: false });
    expect(s.scene.sonars[1]).toMatchObject({ x: 0.5, y: 5.5 });
    expect(serverSays(s)).toBeNull();
  });

  it("a bigger room keeps the end and sonar2 in the corner when they were there", () => {
    const s = run(
      fresh(),
      { type: "resizeRoom", cols: 9, rows: 7 },
      { type: "resizeRoom", cols: 1, rows: 7 },
    );
    expect(s.scene.room).toMatchObject({ cols: 9, rows: 7 });
    expect(s.scene.end).toEqual({ col: 8, row: 6 });
    expect(s.scene.sonars).toEqual(defaultSonars(9, 7));
    expect(s.past).toHaveLength(1); // 1 column is no room: refused
  });
});

describe("selection during a drag", () => {
  it("does not split the drag's undo step (the view refocuses the item it redraws)", () => {
    let s = run(fresh(), { type: "addFurniture" });
    s = edit(s, { type: "moveTo", ref: furniture, x: 3, y: 2, free: false, gesture: 1 });
    s = edit(s, { type: "select", ref: null });
    s = edit(s, { type: "select", ref: furniture });
    s = edit(s, { type: "moveTo", ref: furniture, x: 4, y: 2, free: false, gesture: 1 });
    expect(undo(s).scene.staticObstacles[0]).toMatchObject({ x: 2, y: 2 });
    expect(edit(s, { type: "select", ref: furniture })).toBe(s);
  });
});

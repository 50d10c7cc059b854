import { describe, expect, it } from "vitest";
import { parseScene, SceneError } from "../../../shared/scene.js";

const base = { name: "x", room: { cols: 8, rows: 8 }, robot: { col: 0, row: 0, facing: "s" } };
const box = { name: "a", x: 1, y: 1, w: 1, h: 1 };
const ball = {
  name: "b",
  w: 1,
  h: 1,
  speed: 1,
  path: [
    { x: 1, y: 1 },
    { x: 2, y: 1 },
  ],
};

/** Scenes the loader must refuse, each with the exact message a user gets (file, field, reason). */
const BAD: Array<[string, unknown, string]> = [
  ["not an object", null, "a scene must be a JSON object"],
  ["missing room", { name: "x", robot: base.robot }, "room: is required"],
  ["bad name", { ...base, name: "Bad Name" }, "name: must be 1-40 lowercase letters, digits or '-'"],
  ["fractional cols", { ...base, room: { cols: 8.5, rows: 8 } }, "room.cols: must be an integer"],
  ["string cols", { ...base, room: { cols: "8", rows: 8 } }, "room.cols: must be a number"],
  ["tiny room", { ...base, room: { cols: 1, rows: 8 } }, "room.cols: must be >= 2"],
  ["huge room", { ...base, room: { cols: 8, rows: 401 } }, "room.rows: must be <= 400"],
  ["zero tile", { ...base, room: { cols: 8, rows: 8, tileSize: 0 } }, "room.tileSize: must be > 0"],
  [
    "bad facing",
    { ...base, robot: { col: 0, row: 0, facing: "up" } },
    "robot.facing: must be one of n, e, s, w",
  ],
  [
    "robot outside",
    { ...base, robot: { col: 8, row: 0, facing: "s" } },
    "robot: must be inside the 8×8 room",
  ],
  ["unknown key", { ...base, extra: 1 }, "extra: is not a known field"],
  ["unknown key in start", { ...base, start: { col: 0, row: 0, z: 1 } }, "start.z: is not a known field"],
  [
    "two obstacles with one name",
    { ...base, staticObstacles: [box, { ...box, x: 3 }] },
    'staticObstacles[1].name: "a" is already the name of staticObstacles[0]',
  ],
  [
    "an obstacle named like the walls",
    { ...base, staticObstacles: [{ ...box, name: "floor-border" }] },
    'staticObstacles[0].name: "floor-border" is reserved for the walls of the room',
  ],
  [
    "a ball starting on the robot",
    {
      ...base,
      movingObstacles: [
        {
          ...ball,
          path: [
            { x: 0.2, y: 0 },
            { x: 3, y: 0 },
          ],
        },
      ],
    },
    "movingObstacles[0].path[0]: must not start on the robot's starting tile",
  ],
  [
    "a sonar outside the room",
    { ...base, sonars: [{ name: "sonar1", x: 9, y: 0, facing: "s" }] },
    "sonars[0]: must stand inside the 8×8 room or on its edge",
  ],
  ["start not an object", { ...base, start: "a" }, "start: must be an object"],
  ["end outside", { ...base, end: { col: 0, row: 9 } }, "end: must be inside the 8×8 room"],
  ["end negative", { ...base, end: { col: -1, row: 0 } }, "end.col: must be >= 0"],
  [
    "third box has no width",
    { ...base, staticObstacles: [box, box, { ...box, w: 0 }] },
    "staticObstacles[2].w: must be > 0",
  ],
  [
    "box without x",
    { ...base, staticObstacles: [{ name: "a", y: 1, w: 1, h: 1 }] },
    "staticObstacles[0].x: must be a number",
  ],
  [
    "box outside",
    { ...base, staticObstacles: [{ ...box, x: 7.5 }] },
    "staticObstacles[0]: must lie inside the 8×8 room",
  ],
  [
    "box on the robot",
    { ...base, staticObstacles: [{ ...box, x: 0, y: 0 }] },
    "staticObstacles[0]: must not cover the robot's starting tile",
  ],
  [
    "empty box name",
    { ...base, staticObstacles: [{ ...box, name: "" }] },
    "staticObstacles[0].name: must be 1-40 letters, digits, spaces, '_', '.' or '-'",
  ],
  [
    "window backwards",
    { ...base, staticObstacles: [{ ...box, activeMs: [5, 2] }] },
    "staticObstacles[0].activeMs: the end must be after the start",
  ],
  [
    "window before 0",
    { ...base, staticObstacles: [{ ...box, activeMs: [-5, 2] }] },
    "staticObstacles[0].activeMs[0]: must be >= 0",
  ],
  [
    "one-point path",
    { ...base, movingObstacles: [{ ...ball, path: [{ x: 1, y: 1 }] }] },
    "movingObstacles[0].path: needs at least 2 points",
  ],
  [
    "path leaves the room",
    {
      ...base,
      movingObstacles: [
        {
          ...ball,
          path: [
            { x: 1, y: 1 },
            { x: 7.5, y: 1 },
          ],
        },
      ],
    },
    "movingObstacles[0].path[1]: must keep the obstacle inside the 8×8 room",
  ],
  [
    "path point without y",
    { ...base, movingObstacles: [{ ...ball, path: [{ x: 1 }, { x: 2, y: 1 }] }] },
    "movingObstacles[0].path[0].y: must be a number",
  ],
  [
    "still obstacle",
    { ...base, movingObstacles: [{ ...ball, speed: 0 }] },
    "movingObstacles[0].speed: must be > 0",
  ],
  [
    "unknown sonar",
    { ...base, sonars: [{ name: "sonar3", x: 0, y: 0, facing: "s" }] },
    "sonars[0].name: must be sonar1 or sonar2",
  ],
  [
    "sonar twice",
    {
      ...base,
      sonars: [
        { name: "sonar1", x: 0, y: 0, facing: "s" },
        { name: "sonar1", x: 0, y: 0, facing: "s" },
      ],
    },
    "sonars[1].name: sonar1 is listed twice",
  ],
];

describe("scene validation (shared/scene.ts parseScene)", () => {
  it.each(BAD)("refuses a scene with %s", (_label, data, message) => {
    expect(() => parseScene(data, "bad.json")).toThrow(new SceneError(`bad.json: ${message}`));
  });

  it("fills the defaults: start, end and the two sonars", () => {
    const s = parseScene(base, "ok.json");
    expect(s).toMatchObject({
      start: { col: 0, row: 0 },
      end: { col: 7, row: 7 },
      room: { tileSize: 0.3 },
      sonars: [
        { name: "sonar1", x: 0.5, y: 0, facing: "s" },
        { name: "sonar2", x: 8, y: 7.5, facing: "w" },
      ],
      staticObstacles: [],
      movingObstacles: [],
    });
  });

  it("accepts a box over the robot's tile when it exists only for a while", () => {
    expect(() =>
      parseScene({ ...base, staticObstacles: [{ ...box, x: 0, y: 0, activeMs: [0, 100] }] }),
    ).not.toThrow();
  });
});

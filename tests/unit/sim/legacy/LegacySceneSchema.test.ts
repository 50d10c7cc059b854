import { describe, expect, it } from "vitest";
import { SceneError } from "../../../../shared/scene.js";
import { looksLikeLegacyScene, parseLegacyScene } from "../../../../sim/legacy/LegacySceneSchema.js";
import { legacyConfig } from "./legacyConfigs.js";

const wall = { name: "wall", centerPosition: { x: 0.5, y: 0.5 }, size: { x: 0.1, y: 0.1 } };
const ball = {
  name: "ball",
  position: { x: 0.5, y: 0.5 },
  directionAxis: { x: true, y: false },
  speed: 1,
  range: 2,
};

function without(key: string): Record<string, unknown> {
  const c: Record<string, unknown> = { ...legacyConfig() };
  delete c[key];
  return c;
}

const bad: Array<[string, unknown, string]> = [
  ["not an object", [1, 2], "course.js: a 2018 scene config must be an object"],
  ["no floor", without("floor"), "course.js: floor: is required"],
  ["no player", without("player"), "course.js: player: is required"],
  ["no sonars", without("sonars"), "course.js: sonars: is required"],
  ["no movingObstacles", without("movingObstacles"), "course.js: movingObstacles: is required"],
  ["no staticObstacles", without("staticObstacles"), "course.js: staticObstacles: is required"],
  [
    "a static size above 1",
    legacyConfig({ staticObstacles: [wall, { ...wall, name: "w2", size: { x: 1.2, y: 0.1 } }] }),
    "course.js: staticObstacles[1].size.x: must be between 0 and 1",
  ],
  [
    "a negative centerPosition",
    legacyConfig({ staticObstacles: [{ ...wall, centerPosition: { x: 0.5, y: -0.1 } }] }),
    "course.js: staticObstacles[0].centerPosition.y: must be between 0 and 1",
  ],
  [
    "a player outside the floor",
    legacyConfig({ player: { position: { x: 1.5, y: 0.2 } } }),
    "course.js: player.position.x: must be between 0 and 1",
  ],
  [
    "a sonar position out of range",
    legacyConfig({
      sonars: [{ name: "s", position: { x: 0.1, y: 2 }, senseAxis: { x: true, y: false } }],
    }),
    "course.js: sonars[0].position.y: must be between 0 and 1",
  ],
  [
    "a moving obstacle position out of range",
    legacyConfig({ movingObstacles: [{ ...ball, position: { x: -1, y: 0.5 } }] }),
    "course.js: movingObstacles[0].position.x: must be between 0 and 1",
  ],
  [
    "a floor of size 0",
    legacyConfig({ floor: { size: { x: 0, y: 25 } } }),
    "course.js: floor.size.x: must be > 0",
  ],
  [
    "a floor size given as a string",
    { ...legacyConfig(), floor: { size: { x: "25", y: 25 } } },
    "course.js: floor.size.x: must be a number (got string)",
  ],
  [
    "a sonar sensing both axes",
    legacyConfig({ sonars: [{ name: "s", position: { x: 0.1, y: 0.1 }, senseAxis: { x: true, y: true } }] }),
    "course.js: sonars[0].senseAxis: exactly one of x and y must be true",
  ],
  [
    "a sonar sensing no axis",
    legacyConfig({
      sonars: [{ name: "s", position: { x: 0.1, y: 0.1 }, senseAxis: { x: false, y: false } }],
    }),
    "course.js: sonars[0].senseAxis: exactly one of x and y must be true",
  ],
  [
    "a senseAxis that is not a boolean",
    {
      ...legacyConfig(),
      sonars: [{ name: "s", position: { x: 0.1, y: 0.1 }, senseAxis: { x: 1, y: false } }],
    },
    "course.js: sonars[0].senseAxis.x: must be a boolean (got number)",
  ],
  [
    "a moving obstacle without range",
    { ...legacyConfig(), movingObstacles: [{ ...ball, range: undefined }] },
    "course.js: movingObstacles[0].range: is required",
  ],
  [
    "a name with a character a collision event cannot carry",
    legacyConfig({ staticObstacles: [{ ...wall, name: "wall;1" }] }),
    "course.js: staticObstacles[0].name: must be 1-40 letters, digits, spaces, '_', '.' or '-'",
  ],
  [
    "two problems at once",
    { ...legacyConfig(), player: {}, staticObstacles: [{ ...wall, size: { x: 0.1, y: 7 } }] },
    "course.js: player.position: is required; staticObstacles[0].size.y: must be between 0 and 1",
  ],
];

describe("LegacySceneSchema (the 2018 sceneConfig.js)", () => {
  it.each(bad)("refuses %s, naming the file, the field and the reason", (_what, data, message) => {
    expect(() => parseLegacyScene(data, "course.js")).toThrow(new SceneError(message));
  });

  it("accepts the bounds 0 and 1, and a player without speed; unknown fields are ignored as in 2018", () => {
    const config = parseLegacyScene(
      {
        ...legacyConfig({
          staticObstacles: [{ ...wall, centerPosition: { x: 0, y: 1 }, size: { x: 1, y: 0 } }],
        }),
        player: { position: { x: 0, y: 1 } },
        gui: { open: true },
      },
      "course.js",
    );
    expect(config.staticObstacles[0]?.size).toEqual({ x: 1, y: 0 });
    expect(config.player).toEqual({ position: { x: 0, y: 1 } });
    expect(config).not.toHaveProperty("gui");
  });

  it("tells a 2018 config from a scene by its floor and player keys", () => {
    expect(looksLikeLegacyScene(legacyConfig())).toBe(true);
    expect(looksLikeLegacyScene({ floor: {} })).toBe(false);
    expect(looksLikeLegacyScene({ name: "x", room: {}, robot: {} })).toBe(false);
    expect(looksLikeLegacyScene(null)).toBe(false);
    expect(looksLikeLegacyScene(["floor", "player"])).toBe(false);
  });
});

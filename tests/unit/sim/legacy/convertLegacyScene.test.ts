import { describe, expect, it } from "vitest";
import { parseScene, SceneError, type Scene } from "../../../../shared/scene.js";
import { convertLegacyScene } from "../../../../sim/legacy/convertLegacyScene.js";
import type {
  LegacyMovingObstacle,
  LegacySceneConfig,
  LegacySonar,
  LegacyStaticObstacle,
} from "../../../../sim/legacy/LegacySceneSchema.js";
import { MovingObstacleTrack } from "../../../../sim/MovingObstacleTrack.js";
import { legacyConfig } from "./legacyConfigs.js";

/** Convert, check the result is a valid scene, and return both. */
function convert(config: LegacySceneConfig, tileWorldUnits?: number): { scene: Scene; warnings: string[] } {
  const { scene, warnings } = convertLegacyScene(config, { name: "t", tileWorldUnits });
  return { scene: parseScene(scene, "t.js"), warnings };
}

const box = (name: string, x: number, y: number, w: number, h: number): LegacyStaticObstacle => ({
  name,
  centerPosition: { x, y },
  size: { x: w, y: h },
});

const sphere = (extra: Partial<LegacyMovingObstacle>): LegacyMovingObstacle => ({
  name: "ball",
  position: { x: 0.5, y: 0.5 },
  directionAxis: { x: true, y: false },
  speed: 1,
  range: 2.5,
  ...extra,
});

/** The [BR] walls (spec/virtual-robot-2018.md §1.6). */
const BR_WALLS = [
  box("wallUp", 0.58, 0.98, 0.8, 0.01),
  box("wallDown", 0.42, 0.02, 0.8, 0.01),
  box("wallLeft", 0.02, 0.42, 0.01, 0.8),
  box("wallRight", 0.98, 0.58, 0.01, 0.8),
];

describe("convertLegacyScene: the room and the robot", () => {
  it.each([
    [25, 25, undefined, 10, 10],
    [40, 40, undefined, 16, 16],
    [25, 25, 5, 5, 5],
    [24, 31, undefined, 10, 12],
  ])("a %s × %s floor at %s units a tile is %s × %s tiles", (x, y, tile, cols, rows) => {
    const { scene } = convert(legacyConfig({ floor: { size: { x, y } } }), tile);
    expect(scene.room).toEqual({ cols, rows, tileSize: 0.3 });
  });

  it("refuses a floor too small to make a room", () => {
    expect(() =>
      convertLegacyScene(legacyConfig({ floor: { size: { x: 3, y: 25 } } }), { name: "t" }),
    ).toThrow(new SceneError("floor.size.x: 3 world units at 2.5 a tile make 1 tile; a room needs 2 to 400"));
  });

  it.each([
    [0.14, 0.2, 1, 2],
    [0, 0, 0, 0],
    [1, 1, 9, 9],
    [0.29, 0.71, 2, 7],
    [0.999, 0.5, 9, 5],
  ])("the player at (%s, %s) starts on tile (%s, %s), facing north", (x, y, col, row) => {
    const { scene } = convert(legacyConfig({ player: { position: { x, y } }, sonars: [] }));
    expect(scene.robot).toEqual({ col, row, facing: "n" });
    expect(scene.start).toEqual({ col, row });
  });
});

describe("convertLegacyScene: static obstacles", () => {
  it("flips the y axis: an obstacle at y = 0.98 lies in the top row, one at y = 0.02 in the bottom row", () => {
    const { scene } = convert(
      legacyConfig({
        staticObstacles: [box("top", 0.5, 0.98, 0.2, 0.01), box("bottom", 0.5, 0.02, 0.2, 0.01)],
      }),
    );
    expect(scene.staticObstacles).toEqual([
      { name: "top", x: 4, y: 0.15, w: 2, h: 0.1 },
      { name: "bottom", x: 4, y: 9.75, w: 2, h: 0.1 },
    ]);
  });

  it("keeps the visible size and drops the 2018 padding: a 0.1 box on a 10-tile floor is one tile", () => {
    const { scene, warnings } = convert(
      legacyConfig({
        staticObstacles: [box("middle", 0.48, 0.46, 0.1, 0.1), box("table", 0.35, 0.75, 0.2, 0.1)],
      }),
    );
    expect(scene.staticObstacles).toEqual([
      { name: "middle", x: 4.3, y: 4.9, w: 1, h: 1 },
      { name: "table", x: 2.5, y: 2, w: 2, h: 1 },
    ]);
    expect(warnings).toEqual([]);
  });

  it("converts the [BR] walls inside the room, without clipping", () => {
    const { scene, warnings } = convert(legacyConfig({ staticObstacles: BR_WALLS }));
    expect(scene.staticObstacles).toEqual([
      { name: "wallUp", x: 1.8, y: 0.15, w: 8, h: 0.1 },
      { name: "wallDown", x: 0.2, y: 9.75, w: 8, h: 0.1 },
      { name: "wallLeft", x: 0.15, y: 1.8, w: 0.1, h: 8 },
      { name: "wallRight", x: 9.75, y: 0.2, w: 0.1, h: 8 },
    ]);
    expect(warnings).toEqual([]);
  });

  it("clips an obstacle that reaches past the floor's edge, and says so", () => {
    const { scene, warnings } = convert(
      legacyConfig({ staticObstacles: [box("edge", 0, 0.5, 0.2, 0.2), box("corner", 1, 0, 0.5, 0.3)] }),
    );
    expect(scene.staticObstacles).toEqual([
      { name: "edge", x: 0, y: 4, w: 1, h: 2 },
      { name: "corner", x: 7.5, y: 8.5, w: 2.5, h: 1.5 },
    ]);
    expect(warnings).toEqual([
      'staticObstacles[0] "edge": reaches past the floor\'s edge: clipped to the room',
      'staticObstacles[1] "corner": reaches past the floor\'s edge: clipped to the room',
    ]);
  });

  it("gives a size of 0 a thickness of 0.1 tile, since 2018's padding made it block", () => {
    const { scene, warnings } = convert(legacyConfig({ staticObstacles: [box("line", 0.5, 0.5, 0.4, 0)] }));
    expect(scene.staticObstacles).toEqual([{ name: "line", x: 3, y: 4.95, w: 4, h: 0.1 }]);
    expect(warnings).toEqual([
      'staticObstacles[0] "line": a size of 0 is given 0.1 tiles, so it still blocks as in 2018',
    ]);
  });

  it("drops an obstacle that covers the start tile, and says so", () => {
    const { scene, warnings } = convert(
      legacyConfig({ staticObstacles: [box("box", 0.15, 0.75, 0.1, 0.1), box("ok", 0.5, 0.5, 0.1, 0.1)] }),
    );
    expect(scene.staticObstacles.map((o) => o.name)).toEqual(["ok"]);
    expect(warnings).toEqual(['staticObstacles[0] "box": covers the start tile (1,2): dropped']);
  });

  it("renames clashing names and the reserved floor-border, and says so", () => {
    const { scene, warnings } = convert(
      legacyConfig({
        staticObstacles: [
          box("wall", 0.5, 0.5, 0.1, 0.1),
          box("wall", 0.7, 0.5, 0.1, 0.1),
          box("floor-border", 0.5, 0.3, 0.1, 0.1),
        ],
        movingObstacles: [sphere({ name: "wall", position: { x: 0.5, y: 0.9 } })],
      }),
    );
    expect(scene.staticObstacles.map((o) => o.name)).toEqual(["wall", "wall-2", "floor-border-2"]);
    expect(scene.movingObstacles.map((o) => o.name)).toEqual(["wall-3"]);
    expect(warnings).toEqual([
      'staticObstacles[1] "wall": the name "wall" is taken: renamed "wall-2"',
      'staticObstacles[2] "floor-border": the name "floor-border" is taken: renamed "floor-border-2"',
      'movingObstacles[0] "wall": the name "wall" is taken: renamed "wall-3"',
    ]);
  });
});

describe("convertLegacyScene: sonars", () => {
  const one = (x: number, y: number, axis: "x" | "y"): LegacySonar => ({
    name: "sonar1",
    position: { x, y },
    senseAxis: { x: axis === "x", y: axis === "y" },
  });

  it.each([
    ["y", 0.1, 0.05, { x: 1.5, y: 0.5, facing: "s" }], // top half looks down; on a tile border, the inner tile
    ["y", 0.33, 0.7, { x: 3.5, y: 7, facing: "n" }], // bottom half looks up
    ["x", 0.95, 0.9, { x: 9.5, y: 8.5, facing: "w" }], // right half looks left; the border y = 9 → row 8
    ["x", 0.2, 0.42, { x: 2, y: 4.5, facing: "e" }], // left half looks right
    ["x", 0.5, 0.5, { x: 5, y: 5.5, facing: "e" }], // the middle is not the right half
    ["y", 0, 1, { x: 0.5, y: 10, facing: "n" }], // corners stay on the floor's edge
    ["y", 1, 0.5, { x: 9.5, y: 5, facing: "n" }],
  ] as const)("senseAxis %s at (%s, %s) becomes %j", (axis, x, y, expected) => {
    const { scene } = convert(legacyConfig({ sonars: [one(x, y, axis)] }));
    expect(scene.sonars[0]).toEqual({ name: "sonar1", ...expected });
  });

  it("converts the [BR] sonars: sonar1 looks down column 1, which holds the start; sonar2 looks left along row 8", () => {
    const { scene, warnings } = convert(legacyConfig());
    expect(scene.sonars).toEqual([
      { name: "sonar1", x: 1.5, y: 0.5, facing: "s" },
      { name: "sonar2", x: 9.5, y: 8.5, facing: "w" },
    ]);
    expect(warnings).toEqual([]);
  });

  it("names the first two sonar1 and sonar2, drops the others, and says so", () => {
    const base = legacyConfig().sonars;
    const { scene, warnings } = convert(
      legacyConfig({
        sonars: [
          { ...(base[0] as LegacySonar), name: "sonar-1" },
          { ...(base[1] as LegacySonar), name: "sonar-2" },
          { ...(base[1] as LegacySonar), name: "sonar-3" },
        ],
      }),
    );
    expect(scene.sonars.map((s) => s.name)).toEqual(["sonar1", "sonar2"]);
    // the cleaner's side uses sonar1 and sonar2; 2018 clients still hear the upstream names
    expect(scene.sonars.map((s) => s.legacyName)).toEqual(["sonar-1", "sonar-2"]);
    expect(warnings).toEqual([
      'sonars[0] "sonar-1": is called sonar1 here (2018 clients still hear "sonar-1")',
      'sonars[1] "sonar-2": is called sonar2 here (2018 clients still hear "sonar-2")',
      'sonars[2] "sonar-3": only two sonars are used: dropped',
    ]);
  });

  it("adds a missing sonar1 above the start and the default sonar2, and says so", () => {
    const { scene, warnings } = convert(legacyConfig({ sonars: [] }));
    expect(scene.sonars).toEqual([
      { name: "sonar1", x: 1.5, y: 0, facing: "s" },
      { name: "sonar2", x: 10, y: 9.5, facing: "w" },
    ]);
    expect(scene.end).toEqual({ col: 9, row: 9 });
    expect(warnings).toEqual([
      "no sonar1: one is added on the top edge above the start tile, looking down",
      "no sonar2: one is added on the right edge of the bottom row, looking left",
    ]);
  });

  it("warns when sonar1 does not see the start tile", () => {
    const { warnings } = convert(legacyConfig({ sonars: [one(0.65, 0.05, "y")] }));
    expect(warnings).toContain("sonar1 does not see the start tile (1,2): the cleaner will refuse to start");
  });
});

describe("convertLegacyScene: the end", () => {
  it("is the tile sonar2 sees nearest its corner; in [BR] (9,8) is a wall's, so (8,8)", () => {
    const { scene } = convert(legacyConfig({ staticObstacles: BR_WALLS }));
    expect(scene.end).toEqual({ col: 8, row: 8 });
  });

  it("is the nearest tile of sonar2's beam that the start can reach", () => {
    // a wall down column 5 cuts the room in two; the start (1,2) is on the left
    const { scene, warnings } = convert(legacyConfig({ staticObstacles: [box("split", 0.55, 0.5, 0.1, 1)] }));
    expect(scene.end).toEqual({ col: 4, row: 8 });
    expect(warnings).toEqual([]);
  });

  it("is the nearest free tile, with a warning, when sonar2 sees no reachable tile", () => {
    const sonar2: LegacySonar = {
      name: "sonar2",
      position: { x: 0.95, y: 0.9 },
      senseAxis: { x: false, y: true },
    };
    const base = legacyConfig().sonars[0] as LegacySonar;
    const { scene, warnings } = convert(
      legacyConfig({ sonars: [base, sonar2], staticObstacles: [box("split", 0.55, 0.5, 0.1, 1)] }),
    );
    expect(scene.sonars[1]).toEqual({ name: "sonar2", x: 9.5, y: 9, facing: "n" });
    expect(scene.end).toEqual({ col: 9, row: 8 });
    expect(warnings).toEqual(["end (9,8): no tile sonar2 sees can be reached from the start"]);
  });

  it("drops what covers the whole beam from the end tile, and says so", () => {
    const { scene, warnings } = convert(legacyConfig({ staticObstacles: [box("shelf", 0.5, 0.15, 1, 0.1)] }));
    expect(scene.end).toEqual({ col: 9, row: 8 });
    expect(scene.staticObstacles).toEqual([]);
    expect(warnings).toEqual(['staticObstacles[0] "shelf": covers the end tile (9,8): dropped']);
  });
});

describe("convertLegacyScene: moving obstacles", () => {
  it("swings base ± range at the 2018 average speed (2/π)·range·speed: the spec §1.5 ball", () => {
    const { scene, warnings } = convert(
      legacyConfig({
        floor: { size: { x: 40, y: 40 } },
        player: { position: { x: 0.1, y: 0.2 } },
        movingObstacles: [
          sphere({ name: "moving-obstacle-1", position: { x: 0.5, y: 0.4 }, speed: 1, range: 4 }),
        ],
      }),
    );
    expect(scene.movingObstacles).toEqual([
      {
        name: "moving-obstacle-1",
        w: 0.8, // the sphere of radius 1 world unit
        h: 0.8,
        speed: 1.018592, // (2/π)·4 world units·1 rad/s = 2.546 units/s, at 2.5 units a tile
        path: [
          { x: 6, y: 6 },
          { x: 9.2, y: 6 },
        ],
      },
    ]);
    expect(warnings).toEqual([]);
  });

  it("takes the same time as the 2018 sphere from one end to the other: half a period", () => {
    const { scene } = convert(legacyConfig({ movingObstacles: [sphere({ speed: 0.5, range: 5 })] }));
    const o = scene.movingObstacles[0] as Scene["movingObstacles"][number];
    const halfPeriodMs = (Math.PI / 0.5) * 1000;
    const track = new MovingObstacleTrack(o);
    expect(track.boxAt(0).x).toBeCloseTo(2.6, 6);
    expect(track.boxAt(halfPeriodMs).x).toBeCloseTo(6.6, 4);
    expect(track.boxAt(2 * halfPeriodMs).x).toBeCloseTo(2.6, 4);
  });

  it("clips a huge swing to the room at the speed the 2018 sphere drifted there: [BR]'s speed -0.0008, range 1000", () => {
    const { scene, warnings } = convert(
      legacyConfig({ movingObstacles: [sphere({ speed: -0.0008, range: 1000 })] }),
    );
    const o = scene.movingObstacles[0] as Scene["movingObstacles"][number];
    // a negative speed heads toward base - range first, so the path starts at the other end
    expect(o.path).toEqual([
      { x: 9.2, y: 4.6 },
      { x: 0, y: 4.6 },
    ]);
    expect(o.speed).toBeCloseTo(0.32, 4); // 0.0008 × 1000 = 0.8 world units/s
    expect(warnings).toEqual(['movingObstacles[0] "ball": its swing is clipped to the room']);
  });

  it("matches the 2018 crossing time of a clipped swing", () => {
    // base at x = 0.2 (2 tiles), range 10 world units = 4 tiles: u from -0.4 (x = 0.4) to 1 (x = 6)
    const { scene } = convert(
      legacyConfig({ movingObstacles: [sphere({ position: { x: 0.2, y: 0.5 }, range: 10 })] }),
    );
    const o = scene.movingObstacles[0] as Scene["movingObstacles"][number];
    expect(o.path).toEqual([
      { x: 0, y: 4.6 },
      { x: 5.6, y: 4.6 },
    ]);
    const crossing2018 = Math.asin(1) - Math.asin(-0.4); // seconds at speed 1 rad/s
    expect(5.6 / o.speed).toBeCloseTo(crossing2018, 5);
  });

  it("moves along y, or along both axes at once", () => {
    const { scene } = convert(
      legacyConfig({
        movingObstacles: [
          sphere({
            name: "up",
            position: { x: 0.2, y: 0.3 },
            directionAxis: { x: false, y: true },
            range: 5,
          }),
          sphere({ name: "diag", directionAxis: { x: true, y: true }, range: 2.5 }),
        ],
      }),
    );
    expect(scene.movingObstacles).toEqual([
      {
        name: "up",
        w: 0.8,
        h: 0.8,
        speed: 1.27324,
        path: [
          { x: 1.6, y: 0.6 },
          { x: 1.6, y: 4.6 },
        ],
      },
      {
        name: "diag",
        w: 0.8,
        h: 0.8,
        speed: 0.900316,
        path: [
          { x: 3.6, y: 3.6 },
          { x: 5.6, y: 5.6 },
        ],
      },
    ]);
  });

  it.each([
    ["speed 0", { speed: 0 }],
    ["range 0", { range: 0 }],
    ["no axis", { directionAxis: { x: false, y: false } }],
  ])("makes one that never moves (%s) a static obstacle, and says so", (_what, extra) => {
    const { scene, warnings } = convert(legacyConfig({ movingObstacles: [sphere(extra)] }));
    expect(scene.movingObstacles).toEqual([]);
    expect(scene.staticObstacles).toEqual([{ name: "ball", x: 4.6, y: 4.6, w: 0.8, h: 0.8 }]);
    expect(warnings).toEqual([
      'movingObstacles[0] "ball": it never moves in 2018 (speed, range or directionAxis is 0): converted to a static obstacle',
    ]);
  });

  it("moves a sphere off the floor's edge inside, and says so", () => {
    const { scene, warnings } = convert(
      legacyConfig({ movingObstacles: [sphere({ position: { x: 0.5, y: 1 } })] }),
    );
    expect(scene.movingObstacles[0]?.path).toEqual([
      { x: 3.6, y: 9.2 },
      { x: 5.6, y: 9.2 },
    ]);
    expect(warnings).toEqual(['movingObstacles[0] "ball": moved inside the room along y']);
  });

  it("starts one whose first end is on the start tile from its other end, and says so", () => {
    const { scene, warnings } = convert(
      legacyConfig({
        movingObstacles: [
          sphere({ position: { x: 0.15, y: 0.45 }, directionAxis: { x: false, y: true }, range: 5 }),
        ],
      }),
    );
    expect(scene.movingObstacles[0]?.path).toEqual([
      { x: 1.1, y: 6.1 },
      { x: 1.1, y: 2.1 },
    ]);
    expect(warnings).toEqual([
      'movingObstacles[0] "ball": starts on the start tile: it starts from the other end of its path',
    ]);
  });

  it("drops one that never leaves the start tile, and says so", () => {
    const { scene, warnings } = convert(
      legacyConfig({ movingObstacles: [sphere({ position: { x: 0.15, y: 0.25 }, range: 0.1 })] }),
    );
    expect(scene.movingObstacles).toEqual([]);
    expect(warnings).toEqual(['movingObstacles[0] "ball": stays on the start tile (1,2): dropped']);
  });
});

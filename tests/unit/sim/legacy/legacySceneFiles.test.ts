import { mkdtemp, rm, writeFile } from "node:fs/promises";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { SceneError, type Scene } from "../../../../shared/scene.js";
import { measure } from "../../../../sim/SonarBank.js";
import { overlaps, type Box } from "../../../../sim/Box.js";
import { loadSceneFile, loadSceneFileWithWarnings } from "../../../../sim/sceneLoader.js";
import { legacyConfig } from "./legacyConfigs.js";

const LEGACY = fileURLToPath(new URL("../../../../sim/scenes/legacy/", import.meta.url));

let dir = "";
beforeAll(async () => {
  dir = await mkdtemp(join(tmpdir(), "ddr-legacy-"));
});
afterAll(async () => {
  await rm(dir, { recursive: true, force: true });
});

async function file(name: string, text: string): Promise<string> {
  const path = join(dir, name);
  await writeFile(path, text);
  return path;
}

type Cell = { col: number; row: number };
const tileBox = (c: Cell): Box => ({ x: c.col, y: c.row, w: 1, h: 1 });
const blocked = (scene: Scene, c: Cell) => scene.staticObstacles.some((o) => overlaps(tileBox(c), o));

/** The tiles reachable from the start over tiles no static obstacle touches (ARCHITECTURE.md §5). */
function reachable(scene: Scene): Set<string> {
  const seen = new Set([`${scene.start.col},${scene.start.row}`]);
  const queue: Cell[] = [scene.start];
  for (let i = 0; i < queue.length; i++) {
    const { col, row } = queue[i] as Cell;
    for (const next of [
      { col: col + 1, row },
      { col: col - 1, row },
      { col, row: row + 1 },
      { col, row: row - 1 },
    ]) {
      const key = `${next.col},${next.row}`;
      const inside =
        next.col >= 0 && next.row >= 0 && next.col < scene.room.cols && next.row < scene.room.rows;
      if (!inside || seen.has(key) || blocked(scene, next)) continue;
      seen.add(key);
      queue.push(next);
    }
  }
  return seen;
}

/** What R-Start and R-End need: sonar1 sees the start, sonar2 the end, both clear, the end reachable. */
function expectUsable(scene: Scene): void {
  const [sonar1, sonar2] = scene.sonars;
  expect(sonar1 && measure(sonar1, scene.start.col + 0.5, scene.start.row + 0.5)).not.toBeNull();
  expect(sonar2 && measure(sonar2, scene.end.col + 0.5, scene.end.row + 0.5)).not.toBeNull();
  for (const cell of [scene.start, scene.end]) {
    expect(blocked(scene, cell)).toBe(false);
    for (const o of scene.movingObstacles) {
      // the box swept over the whole path (the hull of its positions)
      const x = Math.min(...o.path.map((p) => p.x));
      const y = Math.min(...o.path.map((p) => p.y));
      const sweep = {
        x,
        y,
        w: Math.max(...o.path.map((p) => p.x)) - x + o.w,
        h: Math.max(...o.path.map((p) => p.y)) - y + o.h,
      };
      expect(overlaps(tileBox(cell), sweep)).toBe(false);
    }
  }
  expect(reachable(scene).has(`${scene.end.col},${scene.end.row}`)).toBe(true);
}

describe("the shipped 2018 scenes (sim/scenes/legacy)", () => {
  it("br-2018.js: the students' [BR] room, 10 × 10 tiles inside four walls, converted without warnings", async () => {
    const { scene, warnings } = await loadSceneFileWithWarnings(`${LEGACY}br-2018.js`);
    expect(warnings).toEqual([]);
    expect(scene).toMatchObject({
      name: "br-2018",
      room: { cols: 10, rows: 10 },
      robot: { col: 1, row: 2, facing: "n" },
      start: { col: 1, row: 2 },
      end: { col: 8, row: 8 },
      sonars: [
        { name: "sonar1", x: 1.5, y: 0.5, facing: "s" },
        { name: "sonar2", x: 9.5, y: 8.5, facing: "w" },
      ],
      movingObstacles: [],
    });
    expect(scene.staticObstacles.map((o) => o.name)).toEqual([
      "wallUp",
      "wallDown",
      "wallLeft",
      "wallRight",
      "middle",
    ]);
    // the walls keep the robot off the outer ring of tiles, as they kept the 2018 robot off it
    expect(reachable(scene).size).toBe(8 * 8 - 4); // the inner 8 × 8 but the 2 × 2 tiles of `middle`
    expectUsable(scene);
  });

  it("example-2018.js: the spec §1.5 example, 16 × 16 tiles, with its ball and its wall", async () => {
    const { scene, warnings } = await loadSceneFileWithWarnings(`${LEGACY}example-2018.js`);
    expect(scene).toMatchObject({
      name: "example-2018",
      room: { cols: 16, rows: 16 },
      start: { col: 8, row: 12 },
      end: { col: 15, row: 15 },
      sonars: [{ name: "sonar1", facing: "w", legacyName: "sonar-1" }, { name: "sonar2" }],
      staticObstacles: [{ name: "static-obstacle-1", x: 0, y: 7.92, w: 6.4, h: 0.16 }],
      movingObstacles: [{ name: "moving-obstacle-1", speed: 1.018592 }],
    });
    expect(warnings).toEqual([
      'example-2018.js: sonars[0] "sonar-1": is called sonar1 here (2018 clients still hear "sonar-1")',
      "example-2018.js: no sonar2: one is added on the right edge of the bottom row, looking left",
    ]);
    expectUsable(scene);
  });

  it("loadSceneFile gives the same scene, without the warnings", async () => {
    const path = `${LEGACY}example-2018.js`;
    expect(await loadSceneFile(path)).toEqual((await loadSceneFileWithWarnings(path)).scene);
  });
});

describe("loadSceneFile with 2018 scenes", () => {
  it("reads a .json file holding a 2018 config as one, and names the scene after the file", async () => {
    const path = await file("Course Room_1.json", JSON.stringify(legacyConfig()));
    const scene = await loadSceneFile(path);
    expect(scene.name).toBe("course-room-1");
    expect(scene.room).toEqual({ cols: 10, rows: 10, tileSize: 0.3 });
  });

  it("still reads a plain scene .json file as a scene", async () => {
    const path = await file(
      "plain.json",
      JSON.stringify({ name: "plain", room: { cols: 4, rows: 4 }, robot: { col: 0, row: 0, facing: "s" } }),
    );
    const { scene, warnings } = await loadSceneFileWithWarnings(path);
    expect(scene.name).toBe("plain");
    expect(warnings).toEqual([]);
  });

  it("names the file, the line and the column of a syntax error in a .js file", async () => {
    const path = await file(
      "broken.js",
      "const config = {\n  floor: { size: { x: 25, y: 25 } },\n  player: position,\n};\nexport default config;\n",
    );
    await expect(loadSceneFile(path)).rejects.toThrow(
      new SceneError('broken.js: line 3, column 11: unexpected "position"'),
    );
  });

  it("names the file, the field and the reason for an invalid 2018 config", async () => {
    const config = legacyConfig({
      staticObstacles: [
        { name: "a", centerPosition: { x: 0.5, y: 0.5 }, size: { x: 0.1, y: 0.1 } },
        { name: "b", centerPosition: { x: 0.5, y: 0.5 }, size: { x: 1.5, y: 0.1 } },
      ],
    });
    const path = await file("course.js", `export default ${JSON.stringify(config)};`);
    await expect(loadSceneFile(path)).rejects.toThrow(
      new SceneError("course.js: staticObstacles[1].size.x: must be between 0 and 1"),
    );
    const json = await file("course.json", JSON.stringify({ ...config, sonars: undefined }));
    await expect(loadSceneFile(json)).rejects.toThrow(
      new SceneError("course.json: sonars: is required; staticObstacles[1].size.x: must be between 0 and 1"),
    );
  });

  it("refuses a null or a non-finite number where a 2018 config has a number, naming the field", async () => {
    // json5 reads null, Infinity and NaN; the scene schema is what refuses them
    const text = JSON.stringify(legacyConfig()).replace('"speed":0.2', "speed: Infinity");
    expect(text).toContain("speed: Infinity");
    await expect(loadSceneFile(await file("infinite.js", `export default ${text}`))).rejects.toThrow(
      /^infinite\.js: player\.speed: /,
    );
    const nulled = JSON.stringify(legacyConfig()).replace('"speed":0.2', "speed: null");
    await expect(loadSceneFile(await file("nulled.js", `export default ${nulled}`))).rejects.toThrow(
      /^nulled\.js: player\.speed: /,
    );
  });

  it("names the file when the floor cannot be a room", async () => {
    const path = await file(
      "tiny.js",
      `export default ${JSON.stringify(legacyConfig({ floor: { size: { x: 2, y: 25 } } }))}`,
    );
    await expect(loadSceneFile(path)).rejects.toThrow(
      new SceneError("tiny.js: floor.size.x: 2 world units at 2.5 a tile make 1 tile; a room needs 2 to 400"),
    );
  });

  it("prefixes conversion warnings with the file's name", async () => {
    const path = await file("warn.js", `export default ${JSON.stringify(legacyConfig({ sonars: [] }))}`);
    const { warnings } = await loadSceneFileWithWarnings(path);
    expect(warnings).toEqual([
      "warn.js: no sonar1: one is added on the top edge above the start tile, looking down",
      "warn.js: no sonar2: one is added on the right edge of the bottom row, looking left",
    ]);
  });
});

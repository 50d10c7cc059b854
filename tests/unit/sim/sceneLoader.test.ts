import { mkdtemp, rm, writeFile } from "node:fs/promises";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { SceneError } from "../../../shared/scene.js";
import { loadSceneFile } from "../../../sim/sceneLoader.js";

let dir = "";

beforeAll(async () => {
  dir = await mkdtemp(join(tmpdir(), "ddr-scenes-"));
});

afterAll(async () => {
  await rm(dir, { recursive: true, force: true });
});

async function file(name: string, text: string): Promise<string> {
  const path = join(dir, name);
  await writeFile(path, text);
  return path;
}

const good = {
  name: "good",
  room: { cols: 6, rows: 6 },
  robot: { col: 0, row: 0, facing: "s" },
  staticObstacles: [{ name: "table", x: 2, y: 2, w: 1, h: 1 }],
};

describe("loadSceneFile", () => {
  it("loads and validates a scene, filling the defaults", async () => {
    const scene = await loadSceneFile(await file("good.json", JSON.stringify(good)));
    expect(scene).toMatchObject({
      name: "good",
      end: { col: 5, row: 5 },
      staticObstacles: [{ name: "table" }],
    });
    expect(scene.sonars).toHaveLength(2);
  });

  it("names the file, the field and the reason for an invalid scene", async () => {
    const bad = {
      ...good,
      staticObstacles: [
        good.staticObstacles[0],
        good.staticObstacles[0],
        { name: "x", x: 1, y: 1, w: 0, h: 1 },
      ],
    };
    const path = await file("bad.json", JSON.stringify(bad));
    await expect(loadSceneFile(path)).rejects.toThrow(
      new SceneError("bad.json: staticObstacles[2].w: must be > 0"),
    );
  });

  it("names the file for a JSON syntax error", async () => {
    const path = await file("broken.json", '{ "name": "x", ');
    const err = await loadSceneFile(path).catch((e: unknown) => e);
    expect(err).toBeInstanceOf(SceneError);
    expect((err as Error).message).toMatch(/^broken\.json: not valid JSON \(/);
  });

  it("names the file when it cannot be read", async () => {
    await expect(loadSceneFile(join(dir, "missing.json"))).rejects.toThrow(
      new SceneError("missing.json: cannot be read (ENOENT)"),
    );
  });

  it("refuses a file too large to be a scene before parsing it", async () => {
    const path = await file("huge.json", " ".repeat(1024 * 1024 + 1));
    await expect(loadSceneFile(path)).rejects.toThrow(new SceneError("huge.json: larger than 1048576 bytes"));
  });
});

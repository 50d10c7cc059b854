import { readFileSync } from "node:fs";
import { mkdtemp, rm, writeFile } from "node:fs/promises";
import os from "node:os";
import path from "node:path";
import fc from "fast-check";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { rejectedInput } from "../../shared/rejectedInput.js";
import { parseScene, SceneError, type Scene } from "../../shared/scene.js";
import { parseJsObjectLiteral } from "../../sim/legacy/parseJsObjectLiteral.js";
import { loadSceneFile } from "../../sim/sceneLoader.js";
import { World } from "../../sim/World.js";
import { fuzzParams } from "./fuzzConfig.js";
import { hostileBytes, hostileJson, namesField, nearMiss, prototypePolluted } from "./hostile.js";

/**
 * Scene files (ARCHITECTURE §5: "a bad one is refused with the file, the field and why") through the real
 * loader, from real files: whatever the bytes, the loader either returns a scene the simulator can run or
 * throws a SceneError that starts with the file's name, counted in the health counters; a valid scene with
 * one field broken is refused naming that field (or parses, when the change kept it valid).
 */
const ROOT = path.resolve(import.meta.dirname, "../..");
const read = (file: string) => readFileSync(path.join(ROOT, file), "utf8");
const VALID_SCENES = ["sim/scenes/mobile-8x8.json", "sim/scenes/furnished-10x10.json"].map(
  (f) => JSON.parse(read(f)) as unknown,
);
const LEGACY_TEXT = read("sim/scenes/legacy/br-2018.js");
/** the 2018 scene as JSON: `floor` and `player` make the loader convert it */
const LEGACY_DOC = parseJsObjectLiteral(LEGACY_TEXT);

let dir: string;
let n = 0;
beforeAll(async () => {
  dir = await mkdtemp(path.join(os.tmpdir(), "ddr-fuzz-scene-"));
});
afterAll(async () => {
  await rm(dir, { recursive: true, force: true });
});

/** A loaded scene, or the refusal's message after the file's name. */
type Outcome = { ok: true; scene: Scene } | { ok: false; message: string };

/** Load `content` from a new file named `name.ext`; a throw other than a SceneError fails the property. */
async function load(content: string | Buffer, ext: ".json" | ".js"): Promise<Outcome & { file: string }> {
  const file = path.join(dir, `fuzz-${++n}${ext}`);
  await writeFile(file, content);
  const before = rejectedInput.snapshot().scene;
  try {
    const scene = await loadSceneFile(file);
    expect(rejectedInput.snapshot().scene).toBe(before);
    return { ok: true, scene, file };
  } catch (err) {
    if (!(err instanceof SceneError))
      throw new Error(`not a SceneError: ${(err as Error).stack}`, { cause: err });
    const label = `${path.basename(file)}: `;
    expect(err.message.startsWith(label)).toBe(true);
    expect(rejectedInput.snapshot().scene).toBe(before + 1);
    return { ok: false, message: err.message.slice(label.length), file };
  } finally {
    expect(prototypePolluted()).toBe(false);
  }
}

/** A scene the loader accepted is one the simulator runs, and validating it again changes nothing. */
function expectUsable(scene: Scene): void {
  expect(parseScene(structuredClone(scene))).toEqual(scene);
  const world = new World(scene);
  expect(world.snapshot().visited).toHaveLength(scene.room.rows);
}

describe("scene files, fuzzed", () => {
  it("arbitrary bytes in a .json file: a SceneError naming the file, or a usable scene", async () => {
    await fc.assert(
      fc.asyncProperty(
        fc.oneof(
          hostileBytes,
          hostileJson.map((v) => JSON.stringify(v) ?? ""),
        ),
        async (content) => {
          const r = await load(content, ".json");
          if (r.ok) expectUsable(r.scene);
        },
      ),
      fuzzParams(200),
    );
  });

  it("a valid scene with one field broken is refused naming that field, or still parses", async () => {
    const cases = fc.constantFrom(...VALID_SCENES).chain((valid) => nearMiss(valid));
    await fc.assert(
      fc.asyncProperty(cases, async (miss) => {
        const r = await load(JSON.stringify(miss.doc), ".json");
        if (r.ok) expectUsable(r.scene);
        else expect(namesField(r.message, miss), r.message).toBe(true);
      }),
      fuzzParams(300),
    );
  });

  it("a 2018 scene (JSON) with one field broken: a SceneError or a usable converted scene", async () => {
    await fc.assert(
      fc.asyncProperty(nearMiss(LEGACY_DOC), async (miss) => {
        const r = await load(JSON.stringify(miss.doc), ".json");
        if (r.ok) expectUsable(r.scene);
      }),
      fuzzParams(200),
    );
  });

  it("a 2018 sceneConfig.js with its text cut, spliced or garbled: a SceneError or a usable scene", async () => {
    const edits = fc.oneof(
      fc.tuple(fc.nat(), fc.nat({ max: 40 })).map(([at, len]) => {
        const i = at % LEGACY_TEXT.length;
        return LEGACY_TEXT.slice(0, i) + LEGACY_TEXT.slice(i + len);
      }),
      fc.tuple(fc.nat(), fc.string({ unit: "binary", maxLength: 12 })).map(([at, s]) => {
        const i = at % LEGACY_TEXT.length;
        return LEGACY_TEXT.slice(0, i) + s + LEGACY_TEXT.slice(i);
      }),
      fc.nat().map((at) => LEGACY_TEXT.slice(0, at % LEGACY_TEXT.length)),
      fc.string({ unit: "binary", maxLength: 400 }),
      fc.integer({ min: 100, max: 20_000 }).map((d) => `export default ${"[".repeat(d)}${"]".repeat(d)};`),
      fc.integer({ min: 100, max: 20_000 }).map((d) => `export default ${"{a:".repeat(d)}1${"}".repeat(d)};`),
    );
    await fc.assert(
      fc.asyncProperty(edits, async (text) => {
        const r = await load(text, ".js");
        if (r.ok) expectUsable(r.scene);
      }),
      fuzzParams(300),
    );
  });
});

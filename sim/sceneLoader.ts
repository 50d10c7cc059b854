import { readFile, stat } from "node:fs/promises";
import { basename, extname } from "node:path";
import { rejectedInput } from "../shared/rejectedInput.js";
import { parseScene, SceneError, type Scene } from "../shared/scene.js";
import { convertLegacyScene } from "./legacy/convertLegacyScene.js";
import { looksLikeLegacyScene, parseLegacyScene } from "./legacy/LegacySceneSchema.js";
import { JsLiteralError, parseJsObjectLiteral } from "./legacy/parseJsObjectLiteral.js";

/** Scene files are small; anything bigger is a mistake, refused before parsing. */
const MAX_SCENE_BYTES = 1024 * 1024;

/** A loaded scene, with what the conversion of a 2018 scene had to change (empty for a scene file). */
export interface LoadedScene {
  scene: Scene;
  warnings: string[];
}

/**
 * Read, parse and validate a scene file. Every failure is a SceneError whose message starts with the file's
 * name, then the field and the reason: `bad.json: staticObstacles[2].w: must be > 0`,
 * `bad.json: not valid JSON (…)`, `bad.json: cannot be read (ENOENT)`.
 *
 * A `.js` file, or a `.json` file whose object has `floor` and `player`, is a 2018 `sceneConfig.js` scene
 * (spec/virtual-robot-2018.md §1.5): it is read without being run, validated and converted (sim/README.md,
 * "2018 scenes"), and named after the file.
 */
export async function loadSceneFile(path: string): Promise<Scene> {
  return (await loadSceneFileWithWarnings(path)).scene;
}

/** loadSceneFile, also returning the conversion warnings of a 2018 scene, for the caller to log. */
export async function loadSceneFileWithWarnings(path: string): Promise<LoadedScene> {
  try {
    return await readScene(path);
  } catch (err) {
    if (err instanceof SceneError) rejectedInput.count("scene");
    throw err;
  }
}

async function readScene(path: string): Promise<LoadedScene> {
  const label = basename(path);
  let text: string;
  try {
    const info = await stat(path);
    if (info.size > MAX_SCENE_BYTES) throw new SceneError(`${label}: larger than ${MAX_SCENE_BYTES} bytes`);
    text = await readFile(path, "utf8");
  } catch (err) {
    if (err instanceof SceneError) throw err;
    const code = (err as NodeJS.ErrnoException).code ?? (err as Error).message;
    throw new SceneError(`${label}: cannot be read (${code})`);
  }
  const isJs = [".js", ".mjs"].includes(extname(path).toLowerCase());
  let data: unknown;
  try {
    data = isJs ? parseJsObjectLiteral(text) : JSON.parse(text);
  } catch (err) {
    if (err instanceof JsLiteralError) throw new SceneError(`${label}: ${err.message}`);
    throw new SceneError(`${label}: not valid JSON (${(err as Error).message})`);
  }
  if (!isJs && !looksLikeLegacyScene(data)) return { scene: parseScene(data, label), warnings: [] };
  return loadLegacy(data, label);
}

function loadLegacy(data: unknown, label: string): LoadedScene {
  const config = parseLegacyScene(data, label);
  let converted;
  try {
    converted = convertLegacyScene(config, { name: sceneNameOf(label) });
  } catch (err) {
    if (err instanceof SceneError) throw new SceneError(`${label}: ${err.message}`);
    throw err;
  }
  // A failure here is a converter bug, not the file's: say which side of the conversion it is on.
  const scene = parseScene(converted.scene, `${label} (converted from 2018)`);
  return { scene, warnings: converted.warnings.map((w) => `${label}: ${w}`) };
}

/** `BR 2018.js` → `br-2018`: a scene name (`^[a-z0-9-]{1,40}$`) from the file's name. */
function sceneNameOf(file: string): string {
  const stem = file.slice(0, file.length - extname(file).length);
  const name = stem
    .toLowerCase()
    .replace(/[^a-z0-9-]+/g, "-")
    .replace(/^-+|-+$/g, "")
    .slice(0, 40)
    .replace(/-+$/, "");
  return name === "" ? "legacy-scene" : name;
}

import { readFile, stat } from "node:fs/promises";
import { basename } from "node:path";
import { parseScene, SceneError, type Scene } from "../shared/scene.js";

/** Scene files are small; anything bigger is a mistake, refused before parsing. */
const MAX_SCENE_BYTES = 1024 * 1024;

/**
 * Read, parse and validate a scene file. Every failure is a SceneError whose message starts with the file's
 * name, then the field and the reason: `bad.json: staticObstacles[2].w: must be > 0`,
 * `bad.json: not valid JSON (…)`, `bad.json: cannot be read (ENOENT)`.
 */
export async function loadSceneFile(path: string): Promise<Scene> {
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
  let data: unknown;
  try {
    data = JSON.parse(text);
  } catch (err) {
    throw new SceneError(`${label}: not valid JSON (${(err as Error).message})`);
  }
  return parseScene(data, label);
}

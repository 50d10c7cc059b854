import { RunFileSchema, type RunFile } from "../../shared/runFile.js";
import { parseScene, SceneError } from "../../shared/scene.js";
import { describeZodError } from "../../shared/validation.js";

/** A run file that is not one: the message names the field and why. */
export class RunFileError extends Error {
  constructor(message: string) {
    super(message);
    this.name = "RunFileError";
  }
}

/** The longest message kept: a hostile file must not make a huge error. */
const MAX_MESSAGE = 600;

/**
 * Check a run file (its JSON text, or the parsed value) the way every reader does (CLI, REST import): the
 * schema, then the scene's own rules (parseScene). Throws a RunFileError naming the field.
 */
export function parseRunFile(input: unknown): RunFile {
  let data: unknown = input;
  if (typeof input === "string") {
    try {
      data = JSON.parse(input);
    } catch (err) {
      throw new RunFileError(`not valid JSON (${(err as Error).message})`);
    }
  }
  const parsed = RunFileSchema.safeParse(data);
  if (!parsed.success) throw new RunFileError(describeZodError(parsed.error).slice(0, MAX_MESSAGE));
  try {
    parseScene(parsed.data.scene, "scene");
  } catch (err) {
    if (err instanceof SceneError) throw new RunFileError(err.message.slice(0, MAX_MESSAGE));
    throw err;
  }
  return parsed.data;
}

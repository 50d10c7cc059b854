import { z } from "zod";
import { RunFileSchema } from "../../shared/runFile.js";

/**
 * The run file's JSON Schema (draft 2020-12), generated from the zod schema: docs/replay.md shows exactly
 * this (tests/unit/docs/replaySchema.test.ts checks it). Print it with
 * `npx tsx -e 'import("./server/replay/runFileJsonSchema.ts").then((m) => console.log(m.runFileJsonSchemaText()))'`.
 * The rules a JSON Schema cannot say (times never go back, a simulated run has a world) are in the doc.
 */
export function runFileJsonSchema(): Record<string, unknown> {
  return z.toJSONSchema(RunFileSchema, { io: "input", unrepresentable: "any" });
}

export function runFileJsonSchemaText(): string {
  return JSON.stringify(runFileJsonSchema(), null, 2);
}

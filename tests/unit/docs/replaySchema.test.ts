import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { runFileJsonSchema } from "../../../server/replay/runFileJsonSchema.js";

// docs/replay.md shows the run file's JSON Schema for people and other programs; it must be the one the
// code checks files against.
describe("docs/replay.md", () => {
  const doc = readFileSync(new URL("../../../docs/replay.md", import.meta.url), "utf8");

  it("shows the JSON Schema generated from shared/runFile.ts", () => {
    const section = doc.slice(doc.indexOf("## JSON Schema"));
    const block = /```json\n([\s\S]*?)\n```/.exec(section)?.[1];
    expect(block, "a ```json block under ## JSON Schema").toBeDefined();
    expect(JSON.parse(block ?? "null")).toEqual(runFileJsonSchema());
  });

  it("names every timeline entry type the schema has", () => {
    const schema = runFileJsonSchema() as {
      properties: {
        timeline: { items: { oneOf: Array<{ properties: { type: { const?: string; enum?: string[] } } }> } };
      };
    };
    const types = schema.properties.timeline.items.oneOf.flatMap(
      (o) => o.properties.type.enum ?? [o.properties.type.const],
    );
    expect(types.length).toBeGreaterThan(8);
    for (const type of types) expect(doc).toContain(`\`${type}\``);
  });
});

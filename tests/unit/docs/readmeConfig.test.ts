import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { ENV_VARS } from "../../../server/config.js";

// The README's Configuration table is the user's reference: every variable the product reads must be in it.
describe("README configuration table", () => {
  const readme = readFileSync(new URL("../../../README.md", import.meta.url), "utf8");
  const table = readme.slice(
    readme.indexOf("## Configuration"),
    readme.indexOf("\n## ", readme.indexOf("## Configuration") + 1),
  );

  it.each(Object.keys(ENV_VARS))("documents %s", (name) => {
    expect(table).toMatch(new RegExp("\\|[^\\n]*`" + name + "`"));
  });
});

import { readdirSync, readFileSync } from "node:fs";
import path from "node:path";
import { describe, expect, it } from "vitest";

const root = path.resolve(import.meta.dirname, "../../../..");

/** Every module specifier a TypeScript file imports or re-exports. */
function importsOf(file: string): string[] {
  const text = readFileSync(file, "utf8");
  return [...text.matchAll(/\b(?:import|export)\b[^;]*?\bfrom\s+"([^"]+)"/g)].map((m) => m[1] ?? "");
}

function tsFiles(dir: string): string[] {
  return readdirSync(path.join(root, dir), { recursive: true, encoding: "utf8" })
    .filter((f) => f.endsWith(".ts"))
    .map((f) => path.join(root, dir, f));
}

/** What `spec`, imported from `file`, resolves to, relative to the repository root. */
function target(file: string, spec: string): string {
  return spec.startsWith(".") ? path.relative(root, path.resolve(path.dirname(file), spec)) : spec;
}

// The TCP protocol is a contract between the sim and the robot adapter (ARCHITECTURE.md §2, §4): it lives in
// shared/protocol, and neither side reaches into the other for it.
describe("the TCP protocol's place", () => {
  it("server/robot imports nothing from sim/", () => {
    const bad = tsFiles("server/robot").flatMap((f) =>
      importsOf(f)
        .map((spec) => target(f, spec))
        .filter((t) => t.startsWith("sim/"))
        .map((t) => `${path.relative(root, f)} → ${t}`),
    );
    expect(bad).toEqual([]);
  });

  it("shared/protocol imports only zod and shared/", () => {
    const files = tsFiles("shared/protocol");
    expect(files.map((f) => path.basename(f))).toEqual(
      expect.arrayContaining(["FrameCodec.ts", "commands.ts", "frames.ts"]),
    );
    const bad = files.flatMap((f) =>
      importsOf(f)
        .map((spec) => target(f, spec))
        .filter((t) => t !== "zod" && !t.startsWith("shared/"))
        .map((t) => `${path.relative(root, f)} → ${t}`),
    );
    expect(bad).toEqual([]);
  });
});

import { mkdir, mkdtemp, readFile, rm, symlink, writeFile } from "node:fs/promises";
import os from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";
import ts from "typescript";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../../..");

/** Relative module specifiers of a source file (`./x.js`, `../y/z.js`), types included (harmless). */
function relativeImports(source: string): string[] {
  const out = new Set<string>();
  for (const m of source.matchAll(/(?:from|import)\s*["'](\.{1,2}\/[^"']+)\.js["']/g))
    if (m[1] !== undefined) out.add(m[1]);
  return [...out];
}

export interface ChildBuild {
  /** the built entry, to run with `node <entry>` */
  entry: string;
  remove(): Promise<void>;
}

/**
 * Transpile a TypeScript entry of this repository and every module it imports by relative path into plain
 * ESM JavaScript in a temp folder (its `node_modules` a link to the repository's), so a test can start it
 * with bare `node` in ~50 ms instead of ~400 ms through tsx: the map-save fault test starts 200 of them.
 * The product's own source is what runs, type annotations stripped (verbatimModuleSyntax keeps imports
 * exact).
 */
export async function buildChild(entryTs: string): Promise<ChildBuild> {
  const out = await mkdtemp(path.join(os.tmpdir(), "ddr-child-"));
  await symlink(path.join(ROOT, "node_modules"), path.join(out, "node_modules"), "dir");
  await writeFile(path.join(out, "package.json"), '{ "type": "module" }\n');
  const seen = new Set<string>();
  const pending = [path.resolve(ROOT, entryTs)];
  while (pending.length > 0) {
    const file = pending.pop() as string;
    if (seen.has(file)) continue;
    seen.add(file);
    const source = await readFile(file, "utf8");
    const js = ts.transpileModule(source, {
      fileName: file,
      compilerOptions: {
        module: ts.ModuleKind.ESNext,
        target: ts.ScriptTarget.ES2022,
        verbatimModuleSyntax: true,
      },
    }).outputText;
    const target = path.join(out, path.relative(ROOT, file)).replace(/\.ts$/, ".js");
    await mkdir(path.dirname(target), { recursive: true });
    await writeFile(target, js);
    for (const spec of relativeImports(source)) pending.push(path.resolve(path.dirname(file), `${spec}.ts`));
  }
  return {
    entry: path.join(out, path.relative(ROOT, path.resolve(ROOT, entryTs))).replace(/\.ts$/, ".js"),
    remove: () => rm(out, { recursive: true, force: true }),
  };
}

import { mkdtemp, readFile, rm, symlink, writeFile } from "node:fs/promises";
import os from "node:os";
import path from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";
import { build, type Plugin } from "esbuild";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../..");

export interface ChildBuild {
  /** the built entry, to run with `node <entry> …args` */
  entry: string;
  remove(): Promise<void>;
}

/**
 * Each module of this repository keeps its own `import.meta.url` (and dirname, filename) in the bundle, so
 * a module that finds files next to it (ROOT, sim/scenes, client/dist) finds them as it does under tsx.
 */
const ownImportMeta: Plugin = {
  name: "own-import-meta",
  setup(b) {
    b.onLoad({ filter: /\.ts$/ }, async ({ path: file }) => {
      if (path.relative(ROOT, file).startsWith("node_modules")) return undefined;
      const source = await readFile(file, "utf8");
      const meta: Record<string, string> = {
        url: pathToFileURL(file).href,
        dirname: path.dirname(file),
        filename: file,
      };
      const contents = source.replace(/\bimport\.meta\.(url|dirname|filename)\b/g, (_, key: string) =>
        JSON.stringify(meta[key]),
      );
      return { contents, loader: "ts" };
    });
  },
};

/**
 * A TypeScript entry of this repository (a CLI, server/main.ts, a test's child) and every module of ours it
 * imports, bundled by esbuild (the transform tsx runs them through) into one ESM file in a temp folder whose
 * `node_modules` links to the repository's: the packages load from there as they do for the source. A test
 * starts it as a process of its own with bare `node`, ~1 s of CPU less per start than through tsx (its
 * loader thread and hooks; twice that through the tsx binary, a second process), which is most of what a
 * CLI test's process costs on this 2-core machine. The product's own source is what runs.
 */
export async function buildChild(entryTs: string): Promise<ChildBuild> {
  const out = await mkdtemp(path.join(os.tmpdir(), "ddr-child-"));
  await symlink(path.join(ROOT, "node_modules"), path.join(out, "node_modules"), "dir");
  await writeFile(path.join(out, "package.json"), '{ "type": "module" }\n');
  const entry = path.join(out, `${path.basename(entryTs, ".ts")}.js`);
  await build({
    entryPoints: [path.resolve(ROOT, entryTs)],
    outfile: entry,
    bundle: true,
    platform: "node",
    format: "esm",
    target: "node20",
    packages: "external",
    plugins: [ownImportMeta],
    logLevel: "warning",
  });
  return { entry, remove: () => rm(out, { recursive: true, force: true }) };
}

import { createHash } from "node:crypto";
import { mkdirSync } from "node:fs";
import path from "node:path";

/**
 * Where `npm run test:quick` keeps a tool's cache (`name`: "eslint", "tsc"): under node_modules/.cache, which
 * git ignores and a fresh `npm ci` empties. The file is named after this checkout, because worktrees that
 * share one node_modules (a symlink) would otherwise overwrite each other's cache on every run.
 */
export function quickCache(name: string, root = process.cwd()): string {
  const dir = path.join(root, "node_modules", ".cache", "ddr-quick");
  mkdirSync(dir, { recursive: true });
  const checkout = createHash("sha256").update(path.resolve(root)).digest("hex").slice(0, 12);
  return path.join(dir, `${name}-${checkout}`);
}

/**
 * `npm run test:quick`'s lint: ESLint and Prettier on the files that differ from main (committed on this
 * branch, staged, unstaged or new), not the whole tree; `npm run lint` checks everything. BASE=<rev> picks
 * another base. Exits non-zero when either finds a problem; with nothing changed there is nothing to run
 * (ESLint without files would lint the whole tree, Prettier without files would wait on stdin).
 *
 * ESLint keeps a cache (tests/tools/quickCache.ts), so a file unchanged since the last run is not linted
 * again. Its key is the file's content and the config, not the types the file imports: a change elsewhere
 * that makes an unchanged file wrong (a function that became async, so a call now floats) shows in
 * `npm run lint` and `npm test`, which run without the cache.
 */
import { execFileSync, spawnSync } from "node:child_process";
import { existsSync, statSync } from "node:fs";
import { quickCache } from "./quickCache.js";

const base = process.env.BASE ?? "main";
const git = (...args: string[]) =>
  execFileSync("git", args, { encoding: "utf8" })
    .split("\n")
    .map((l) => l.trim())
    .filter(Boolean);

const mergeBase = git("merge-base", base, "HEAD")[0] ?? base;
const changed = [
  ...new Set([
    ...git("diff", "--name-only", mergeBase),
    ...git("ls-files", "--others", "--exclude-standard"),
  ]),
].filter((f) => existsSync(f) && statSync(f).isFile());
const lintable = changed.filter((f) => /\.(ts|js|mjs|cjs)$/.test(f));
const formattable = changed.filter((f) => /\.(ts|js|mjs|cjs|json|md|css|html|ya?ml)$/.test(f));

process.stdout.write(
  `lint: ${changed.length} files changed since ${base} (${mergeBase.slice(0, 8)}): ` +
    `${lintable.length} to lint, ${formattable.length} to format-check\n`,
);
const run = (cmd: string, options: string[], files: string[]) =>
  files.length === 0 || spawnSync("npx", [cmd, ...options, ...files], { stdio: "inherit" }).status === 0;
const ok = [
  run(
    "eslint",
    ["--no-warn-ignored", "--cache", "--cache-strategy", "content", "--cache-location", quickCache("eslint")],
    lintable,
  ),
  run("prettier", ["--check", "--ignore-unknown"], formattable),
];
process.exit(ok.every(Boolean) ? 0 : 1);

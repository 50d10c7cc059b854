/**
 * `npm run test:quick`'s lint: ESLint and Prettier on the files that differ from main (committed on this
 * branch, staged, unstaged or new), not the whole tree; `npm run lint` checks everything. BASE=<rev> picks
 * another base. Exits non-zero when either finds a problem.
 */
import { execFileSync, spawnSync } from "node:child_process";
import { existsSync } from "node:fs";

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
].filter((f) => existsSync(f));
const lintable = changed.filter((f) => /\.(ts|js|mjs|cjs)$/.test(f));
const formattable = changed.filter((f) => /\.(ts|js|mjs|cjs|json|md|css|html|ya?ml)$/.test(f));

process.stdout.write(`lint: ${changed.length} files changed since ${base} (${mergeBase.slice(0, 8)})\n`);
const run = (cmd: string, args: string[]) =>
  args.length === 0 || spawnSync("npx", [cmd, ...args], { stdio: "inherit" }).status === 0;
const ok = [
  run("eslint", ["--no-warn-ignored", ...lintable]),
  run("prettier", ["--check", "--ignore-unknown", ...formattable]),
];
process.exit(ok.every(Boolean) ? 0 : 1);

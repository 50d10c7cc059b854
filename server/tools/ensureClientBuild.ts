import { createHash } from "node:crypto";
import { mkdir, readdir, readFile, rename, rm, writeFile } from "node:fs/promises";
import path from "node:path";
import { setTimeout as delay } from "node:timers/promises";
import type { Logger } from "../../shared/logger.js";

/** The file in a build that names the sources it was built from. */
export const SOURCE_HASH_FILE = ".source-hash";

export interface ClientBuildOptions {
  /** the checkout's root: sources, the build and the lock are paths below it */
  root: string;
  /** what the client is built from, relative to root (folders are read whole; `outDir` never counts) */
  sources: readonly string[];
  /** the served build, relative to root */
  outDir: string;
  /** builds the client into `dir` (an absolute path; empty or missing) */
  build: (dir: string) => Promise<void>;
  logger: Logger;
  /** how often a waiting process looks whether the other one's build is done (ms) */
  retryMs?: number;
  /** how long it waits for another process's build before it gives up (ms) */
  waitMs?: number;
}

/**
 * `npm start` with the console role: build the browser client only when the build is missing or was made
 * from other sources (a content hash, so a checkout that only touches files does not rebuild), and never
 * collide with another `npm start` of the same checkout. One process builds at a time under a lock folder
 * (mkdir is atomic; its `pid` file lets a later start take over the lock of a process that died); the
 * build goes into a temporary folder that is renamed into place, so a console never serves half a build.
 * A process that waited for the lock looks again and finds the other's build fresh. Returns what it did.
 */
export async function ensureClientBuild(opts: ClientBuildOptions): Promise<"fresh" | "built"> {
  const outDir = path.join(opts.root, opts.outDir);
  const want = await sourceHash(opts.root, opts.sources, opts.outDir);
  if ((await builtFrom(outDir)) === want) return "fresh";
  const lock = `${outDir}.lock`;
  await acquire(lock, opts);
  try {
    if ((await builtFrom(outDir)) === want) return "fresh"; // another start built it while this one waited
    opts.logger.info({ outDir: opts.outDir }, "building the browser client (missing or out of date)");
    const tmp = `${outDir}.tmp-${process.pid}`;
    const old = `${outDir}.old-${process.pid}`;
    await rm(tmp, { recursive: true, force: true });
    await opts.build(tmp);
    await writeFile(path.join(tmp, SOURCE_HASH_FILE), `${want}\n`);
    await rm(old, { recursive: true, force: true });
    await rename(outDir, old).catch((err: NodeJS.ErrnoException) => {
      if (err.code !== "ENOENT") throw err;
    });
    await rename(tmp, outDir);
    await rm(old, { recursive: true, force: true });
    return "built";
  } finally {
    await rm(lock, { recursive: true, force: true });
  }
}

/** sha256 over every source file's path and bytes, in a fixed order. */
export async function sourceHash(root: string, sources: readonly string[], outDir: string): Promise<string> {
  const hash = createHash("sha256");
  const skip = path.normalize(outDir);
  const visit = async (rel: string): Promise<void> => {
    const full = path.join(root, rel);
    const entries = await readdir(full, { withFileTypes: true }).catch((err: NodeJS.ErrnoException) => {
      if (err.code === "ENOTDIR") return null;
      throw err;
    });
    if (entries === null) {
      hash
        .update(`${rel}\0`)
        .update(await readFile(full))
        .update("\0");
      return;
    }
    for (const e of entries.sort((a, b) => (a.name < b.name ? -1 : 1))) {
      const child = path.join(rel, e.name);
      // the build, its lock and temporary folders, editor and tool dot-files are not sources
      if (child === skip || child.startsWith(`${skip}.`) || e.name.startsWith(".")) continue;
      if (e.isDirectory() || e.isFile()) await visit(child);
    }
  };
  for (const s of sources) await visit(path.normalize(s));
  return hash.digest("hex");
}

async function builtFrom(outDir: string): Promise<string | null> {
  try {
    return (await readFile(path.join(outDir, SOURCE_HASH_FILE), "utf8")).trim();
  } catch {
    return null;
  }
}

async function acquire(lock: string, opts: ClientBuildOptions): Promise<void> {
  const deadline = Date.now() + (opts.waitMs ?? 300_000);
  let told = false;
  for (;;) {
    try {
      await mkdir(lock);
      await writeFile(path.join(lock, "pid"), `${process.pid}\n`);
      return;
    } catch (err) {
      if ((err as NodeJS.ErrnoException).code !== "EEXIST") throw err;
    }
    const owner = Number((await readFile(path.join(lock, "pid"), "utf8").catch(() => "")).trim());
    if (owner > 0 && !alive(owner)) {
      opts.logger.warn({ pid: owner }, "taking over the client build lock of a process that is gone");
      await rm(lock, { recursive: true, force: true });
      continue;
    }
    if (Date.now() > deadline)
      throw new Error(`the client build lock ${lock} is still held${owner ? ` by pid ${owner}` : ""}`);
    if (!told) opts.logger.info({ pid: owner || undefined }, "waiting for another start's client build");
    told = true;
    await delay(opts.retryMs ?? 250);
  }
}

function alive(pid: number): boolean {
  try {
    process.kill(pid, 0);
    return true;
  } catch (err) {
    return (err as NodeJS.ErrnoException).code === "EPERM";
  }
}

import { spawnSync } from "node:child_process";
import { mkdir, mkdtemp, readdir, readFile, rm, writeFile } from "node:fs/promises";
import os from "node:os";
import path from "node:path";
import { afterEach, beforeEach, describe, expect, it } from "vitest";
import { silentLogger } from "../../../../shared/logger.js";
import {
  ensureClientBuild,
  SOURCE_HASH_FILE,
  type ClientBuildOptions,
} from "../../../../server/tools/ensureClientBuild.js";

/** A checkout with a client source and a build function that copies it (counting its calls). */
describe("ensureClientBuild", () => {
  let root: string;
  let builds: number;
  let opts: ClientBuildOptions;
  beforeEach(async () => {
    root = await mkdtemp(path.join(os.tmpdir(), "ddr-client-build-"));
    await mkdir(path.join(root, "client", "src"), { recursive: true });
    await writeFile(path.join(root, "client", "src", "main.ts"), "export const v = 1;\n");
    await writeFile(path.join(root, "lock.json"), "{}\n");
    builds = 0;
    opts = {
      root,
      sources: ["client", "lock.json"],
      outDir: path.join("client", "dist"),
      logger: silentLogger,
      retryMs: 5,
      build: async (dir) => {
        builds++;
        await mkdir(dir, { recursive: true });
        const src = await readFile(path.join(root, "client", "src", "main.ts"), "utf8");
        await writeFile(path.join(dir, "index.js"), src);
      },
    };
  });
  afterEach(async () => {
    await rm(root, { recursive: true, force: true });
  });
  const served = () => readFile(path.join(root, "client", "dist", "index.js"), "utf8");

  it("builds when the build is missing, then not again while the sources are the same", async () => {
    expect(await ensureClientBuild(opts)).toBe("built");
    expect(await ensureClientBuild(opts)).toBe("fresh");
    expect(builds).toBe(1);
    expect(await served()).toBe("export const v = 1;\n");
    expect(await readFile(path.join(root, "client", "dist", SOURCE_HASH_FILE), "utf8")).toMatch(
      /^[0-9a-f]{64}\n$/,
    );
    // nothing left beside the build: no lock, no temporary folder
    expect((await readdir(path.join(root, "client"))).sort()).toEqual(["dist", "src"]);
  });

  it("rebuilds when a source changes or is added, whatever the files' times", async () => {
    await ensureClientBuild(opts);
    await writeFile(path.join(root, "client", "src", "main.ts"), "export const v = 2;\n");
    expect(await ensureClientBuild(opts)).toBe("built");
    expect(await served()).toBe("export const v = 2;\n");
    await writeFile(path.join(root, "lock.json"), '{"three":"1"}\n');
    expect(await ensureClientBuild(opts)).toBe("built");
    await writeFile(path.join(root, "client", "src", "extra.ts"), "");
    expect(await ensureClientBuild(opts)).toBe("built");
    expect(builds).toBe(4);
  });

  it("three starts at once build once; the others wait and find it fresh", async () => {
    const results = await Promise.all([
      ensureClientBuild(opts),
      ensureClientBuild(opts),
      ensureClientBuild(opts),
    ]);
    expect(results.sort()).toEqual(["built", "fresh", "fresh"]);
    expect(builds).toBe(1);
    expect(await served()).toBe("export const v = 1;\n");
  });

  it("a failed build keeps the last good build and frees the lock", async () => {
    await ensureClientBuild(opts);
    await writeFile(path.join(root, "client", "src", "main.ts"), "export const v = 3;\n");
    await expect(
      ensureClientBuild({ ...opts, build: () => Promise.reject(new Error("syntax error in main.ts")) }),
    ).rejects.toThrow(/syntax error/);
    expect(await served()).toBe("export const v = 1;\n");
    expect(await ensureClientBuild(opts)).toBe("built");
  });

  it("takes over the lock of a process that is gone", async () => {
    const gone = spawnSync(process.execPath, ["-e", ""]).pid;
    await mkdir(path.join(root, "client", "dist.lock"));
    await writeFile(path.join(root, "client", "dist.lock", "pid"), `${gone}\n`);
    expect(await ensureClientBuild(opts)).toBe("built");
  });

  it("gives up on a lock a live process holds for too long, naming it", async () => {
    await mkdir(path.join(root, "client", "dist.lock"));
    await writeFile(path.join(root, "client", "dist.lock", "pid"), `${process.pid}\n`);
    await expect(ensureClientBuild({ ...opts, waitMs: 20 })).rejects.toThrow(
      new RegExp(`dist\\.lock is still held by pid ${process.pid}`),
    );
    expect(builds).toBe(0);
  });
});

import { existsSync, promises as fs } from "node:fs";
import path from "node:path";
import type { Logger } from "../../shared/logger.js";
import type { RunFile } from "../../shared/runFile.js";
import { removeStrayTemps, writeFileAtomic } from "../atomicWrite.js";

/** A recording's file name: letters, digits, '-' and '.', ending in .json (never a path). */
const NAME_RE = /^[a-z0-9][a-z0-9.-]{0,80}\.json$/;

/**
 * The run files under DATA_DIR/recordings, one a run, written atomically (server/atomicWrite.ts) and
 * bounded: after each save the oldest go until at most `keep` files and `maxBytes` remain. A history row
 * points to its file by name; a live run's name is `{robot}-{runStarted}.json` (both sides know it without
 * talking: the recorder in the sim's process, the history in the console's).
 */
export class RecordingStore {
  readonly dir: string;

  constructor(
    dataDir: string,
    private readonly limits: { keep: number; maxBytes: number },
    private readonly logger: Logger,
  ) {
    this.dir = path.join(path.resolve(dataDir), "recordings");
  }

  /** The name of a live run's recording. */
  static nameOf(robot: string, runStarted: number): string {
    return `${robot}-${Math.round(runStarted)}.json`;
  }

  async save(name: string, file: RunFile): Promise<void> {
    if (this.limits.keep === 0) return;
    const target = this.pathOf(name);
    await writeFileAtomic(target, `${JSON.stringify(file)}\n`);
    await removeStrayTemps(target);
    await this.prune();
  }

  /** The file's text, or null when there is none (never recorded, or pruned). */
  async read(name: string): Promise<string | null> {
    try {
      return await fs.readFile(this.pathOf(name), "utf8");
    } catch (err) {
      if ((err as NodeJS.ErrnoException).code === "ENOENT") return null;
      throw err;
    }
  }

  /** Synchronous, for the history's list (a stat per row, of at most 500 rows). */
  hasSync(name: string): boolean {
    return NAME_RE.test(name) && existsSync(path.join(this.dir, name));
  }

  private pathOf(name: string): string {
    if (!NAME_RE.test(name))
      throw new Error(`recording name ${JSON.stringify(name.slice(0, 90))} is not valid`);
    return path.join(this.dir, name);
  }

  /** Oldest first (by modification time), drop what is over either limit. */
  private async prune(): Promise<void> {
    const names = (await fs.readdir(this.dir)).filter((n) => NAME_RE.test(n));
    const files = await Promise.all(
      names.map(async (name) => {
        const s = await fs.stat(path.join(this.dir, name)).catch(() => null);
        return { name, mtime: s?.mtimeMs ?? 0, size: s?.size ?? 0 };
      }),
    );
    files.sort((a, b) => b.mtime - a.mtime || b.name.localeCompare(a.name));
    let bytes = 0;
    for (const [i, f] of files.entries()) {
      bytes += f.size;
      // the newest always stays, even alone over the size limit: it is the run just recorded
      if (i === 0 || (i < this.limits.keep && bytes <= this.limits.maxBytes)) continue;
      await fs.rm(path.join(this.dir, f.name), { force: true });
      this.logger.info({ recording: f.name }, "old recording removed (RECORDINGS_KEEP / RECORDINGS_MAX_MB)");
    }
  }
}

/** The deployment's store: DATA_DIR/recordings with RECORDINGS_KEEP and RECORDINGS_MAX_MB. */
export function recordingStoreOf(
  config: { dataDir: string; recordingsKeep: number; recordingsMaxMb: number },
  logger: Logger,
): RecordingStore {
  return new RecordingStore(
    config.dataDir,
    { keep: config.recordingsKeep, maxBytes: config.recordingsMaxMb * 1024 * 1024 },
    logger.child({ component: "recordings" }),
  );
}

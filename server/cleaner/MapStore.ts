import { promises as fs } from "node:fs";
import path from "node:path";
import type { Logger } from "../../shared/logger.js";
import { rejectedInput } from "../../shared/rejectedInput.js";
import { SavedMapSchema, type SavedMap } from "../../shared/savedMap.js";
import { describeZodError } from "../../shared/validation.js";
import { removeStrayTemps, writeFileAtomic } from "../atomicWrite.js";

export { SavedMapSchema, type SavedMap } from "../../shared/savedMap.js";

/**
 * Reads and writes room maps (R-Map). A save writes a temp file in the same folder, fsyncs it, renames it
 * over the map (atomic within a file system) and fsyncs the folder (so the rename itself survives a power
 * cut): a kill -9 or a crash at any point leaves the old map or the new one, whole, never a truncated file
 * (tests/integration/faults/map-save-kill.test.ts kills a saver 200 times to check it). A temp file left by
 * a killed saver is never read, and removed by the next save or load once its writer (the pid in its name)
 * is gone. A corrupt map is reported in one log line, renamed `.corrupt` for a person to look at, and
 * treated as no map.
 */
export class MapStore {
  constructor(
    private readonly dir: string,
    private readonly logger: Logger,
  ) {}

  fileOf(room: string): string {
    return path.join(this.dir, `${room}.json`);
  }

  async load(room: string, cols: number, rows: number): Promise<SavedMap | null> {
    const file = this.fileOf(room);
    await this.removeStrayTemps(file);
    let text: string;
    try {
      text = await fs.readFile(file, "utf8");
    } catch (err) {
      if ((err as NodeJS.ErrnoException).code === "ENOENT") return null;
      throw err;
    }
    const problem = this.check(text, room, cols, rows);
    if (typeof problem !== "string") return problem;
    rejectedInput.count("map");
    const corrupt = `${file}.corrupt`;
    await fs.rename(file, corrupt);
    this.logger.warn(
      { file, problem, movedTo: corrupt },
      `map ${file} is corrupt (${problem}); starting from an empty map`,
    );
    return null;
  }

  async save(map: SavedMap): Promise<void> {
    const parsed = SavedMapSchema.safeParse(map);
    if (!parsed.success)
      throw new Error(`refusing to save an invalid map: ${describeZodError(parsed.error)}`);
    const file = this.fileOf(map.room);
    await this.removeStrayTemps(file);
    await writeFileAtomic(file, `${JSON.stringify(map, null, 2)}\n`);
    this.logger.info({ room: map.room, file }, "map saved");
  }

  private async removeStrayTemps(file: string): Promise<void> {
    for (const name of await removeStrayTemps(file))
      this.logger.info({ file: name }, "removed a temp file left by an interrupted map save");
  }

  private check(text: string, room: string, cols: number, rows: number): SavedMap | string {
    let data: unknown;
    try {
      data = JSON.parse(text);
    } catch (err) {
      return `not valid JSON: ${(err as Error).message}`;
    }
    const parsed = SavedMapSchema.safeParse(data);
    if (!parsed.success) return describeZodError(parsed.error);
    const m = parsed.data;
    if (m.room !== room || m.cols !== cols || m.rows !== rows)
      return `it is for ${m.room} ${m.cols}×${m.rows}, not ${room} ${cols}×${rows}`;
    return m;
  }
}

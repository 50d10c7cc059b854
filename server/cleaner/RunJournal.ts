import { promises as fs } from "node:fs";
import path from "node:path";
import { z } from "zod";
import type { Logger } from "../../shared/logger.js";
import { assertRobotId } from "../../shared/topics.js";
import { parseJsonWith } from "../../shared/validation.js";
import { writeFileAtomic } from "../atomicWrite.js";

/** What the cleaner notes in DATA_DIR while a run is on: enough to say, after a crash, which run it was. */
export const RunJournalEntrySchema = z
  .object({
    robot: z.string(),
    room: z.string(),
    /** the console user who pressed START */
    user: z.string().nullable(),
    /** the session's startedAt (clock ms): the console's history names the run by it */
    startedAt: z.number(),
  })
  .strict();
export type RunJournalEntry = z.infer<typeof RunJournalEntrySchema>;

/** What `recover()` found: the run that was on when the process died, or an unreadable journal. */
export type Recovered = { entry: RunJournalEntry } | { corrupt: string };

/**
 * The cleaner's run journal: `DATA_DIR/cleaner-run-{robot}.json`, written (atomically) when a run begins
 * and removed when it ends. A journal found at boot means the process died mid-run (kill -9, power cut):
 * the robot may still be moving and the console never heard how the run ended. The file is tiny and
 * written twice per run, so it costs nothing while cleaning. Errors are logged, never thrown: a journal
 * that cannot be written must not stop a robot from cleaning.
 */
export class RunJournal {
  readonly file: string;

  constructor(
    dataDir: string,
    robot: string,
    private readonly logger: Logger,
  ) {
    this.file = path.join(dataDir, `cleaner-run-${assertRobotId(robot)}.json`);
  }

  async begin(entry: RunJournalEntry): Promise<void> {
    try {
      await writeFileAtomic(this.file, `${JSON.stringify(entry)}\n`);
    } catch (err) {
      this.logger.error({ file: this.file, err: (err as Error).message }, "could not write the run journal");
    }
  }

  async end(): Promise<void> {
    try {
      await fs.rm(this.file, { force: true });
    } catch (err) {
      this.logger.error({ file: this.file, err: (err as Error).message }, "could not clear the run journal");
    }
  }

  /** The run a previous process left unfinished, or null; the journal is cleared either way. */
  async recover(): Promise<Recovered | null> {
    let text: string;
    try {
      text = await fs.readFile(this.file, "utf8");
    } catch (err) {
      if ((err as NodeJS.ErrnoException).code === "ENOENT") return null;
      // unreadable (permissions, a directory): treat it as a run we know nothing about, to halt the robot
      return { corrupt: `cannot read ${this.file}: ${(err as Error).message}` };
    }
    await this.end();
    const parsed = parseJsonWith(RunJournalEntrySchema, text);
    if (parsed.ok) return { entry: parsed.value };
    return { corrupt: `${this.file} is not a run journal: ${parsed.error}` };
  }
}

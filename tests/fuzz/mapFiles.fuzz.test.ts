import { existsSync } from "node:fs";
import { mkdtemp, readFile, rm, writeFile } from "node:fs/promises";
import os from "node:os";
import path from "node:path";
import fc from "fast-check";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { MapStore, SavedMapSchema, type SavedMap } from "../../server/cleaner/MapStore.js";
import { rejectedInput } from "../../shared/rejectedInput.js";
import { RecordingLogger } from "../helpers/RecordingLogger.js";
import { fuzzParams } from "./fuzzConfig.js";
import { hostileBytes, hostileJson, nearMiss, prototypePolluted } from "./hostile.js";

/**
 * Map files (R-Map; ARCHITECTURE §5) through the real MapStore, from real files: whatever is in
 * maps/{room}.json, `load` never throws; it returns a map valid for this room, or null with the file set
 * aside as `.corrupt` (unchanged, for a person to look at), one warning naming the file, and the health
 * counter one higher.
 */
const ROOM = "fuzz-room";
const COLS = 6;
const ROWS = 4;
const VALID: SavedMap = {
  room: ROOM,
  cols: COLS,
  rows: ROWS,
  cells: ["000000", "00x000", "0000x0", "000000"],
};

let dir: string;
beforeAll(async () => {
  dir = await mkdtemp(path.join(os.tmpdir(), "ddr-fuzz-map-"));
});
afterAll(async () => {
  await rm(dir, { recursive: true, force: true });
});

async function loadFrom(content: string | Buffer): Promise<void> {
  const log = new RecordingLogger();
  const store = new MapStore(dir, log);
  const file = store.fileOf(ROOM);
  await rm(`${file}.corrupt`, { force: true });
  await writeFile(file, content);
  const before = rejectedInput.snapshot().map;

  const map = await store.load(ROOM, COLS, ROWS);

  expect(prototypePolluted()).toBe(false);
  if (map) {
    expect(SavedMapSchema.parse(map)).toEqual(map);
    expect(map).toMatchObject({ room: ROOM, cols: COLS, rows: ROWS });
    expect(rejectedInput.snapshot().map).toBe(before);
    expect(log.messages("warn")).toEqual([]);
    return;
  }
  expect(existsSync(file)).toBe(false);
  expect(await readFile(`${file}.corrupt`)).toEqual(Buffer.from(content));
  expect(rejectedInput.snapshot().map).toBe(before + 1);
  const warnings = log.lines.filter((l) => l.level === "warn");
  expect(warnings).toHaveLength(1);
  expect(warnings[0]?.msg).toContain(`map ${file} is corrupt (`);
}

describe("map files, fuzzed", () => {
  it("arbitrary bytes or JSON: the map for this room, or null with the file set aside and counted", async () => {
    await fc.assert(
      fc.asyncProperty(
        fc.oneof(
          hostileBytes,
          hostileJson.map((v) => JSON.stringify(v) ?? ""),
        ),
        (content) => loadFrom(content),
      ),
      fuzzParams(150),
    );
  });

  it("a valid map with one thing wrong (a cell, a row, the size, the room): the same rule", async () => {
    await fc.assert(
      fc.asyncProperty(nearMiss(VALID), (miss) => loadFrom(JSON.stringify(miss.doc))),
      fuzzParams(150),
    );
  });

  it("the valid map itself loads as it was saved (the properties above are not vacuous)", async () => {
    const store = new MapStore(dir, new RecordingLogger());
    await store.save(VALID);
    expect(await store.load(ROOM, COLS, ROWS)).toEqual(VALID);
  });
});

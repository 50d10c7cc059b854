import { mkdtemp, readdir, readFile, writeFile } from "node:fs/promises";
import os from "node:os";
import path from "node:path";
import { describe, expect, it } from "vitest";
import { MapStore } from "../../../../server/cleaner/MapStore.js";
import { RecordingLogger } from "../../../helpers/RecordingLogger.js";

describe("MapStore", () => {
  it("saves atomically and loads the same map", async () => {
    const dir = await mkdtemp(path.join(os.tmpdir(), "maps-"));
    const store = new MapStore(dir, new RecordingLogger());
    const map = { room: "r", cols: 3, rows: 2, cells: ["0x0", "000"] };
    await store.save(map);
    expect(await store.load("r", 3, 2)).toEqual(map);
    expect(await readdir(dir)).toEqual(["r.json"]); // no temp file left behind
  });

  it("returns null when there is no map", async () => {
    const dir = await mkdtemp(path.join(os.tmpdir(), "maps-"));
    expect(await new MapStore(dir, new RecordingLogger()).load("r", 3, 2)).toBeNull();
  });

  it.each([
    ["truncated JSON", '{"room":"r","cols":3,'],
    ["wrong states", JSON.stringify({ room: "r", cols: 3, rows: 2, cells: ["0t0", "000"] })],
    ["wrong size", JSON.stringify({ room: "r", cols: 4, rows: 2, cells: ["0000", "0000"] })],
  ])("renames a corrupt map (%s) to .corrupt, logs one line, and starts empty", async (_name, text) => {
    const dir = await mkdtemp(path.join(os.tmpdir(), "maps-"));
    await writeFile(path.join(dir, "r.json"), text);
    const logger = new RecordingLogger();
    expect(await new MapStore(dir, logger).load("r", 3, 2)).toBeNull();
    const lines = logger.messages("warn");
    expect(lines).toHaveLength(1);
    expect(lines[0]).toMatch(/r\.json is corrupt/);
    expect(await readFile(path.join(dir, "r.json.corrupt"), "utf8")).toBe(text);
  });

  it("refuses to save an invalid map", async () => {
    const dir = await mkdtemp(path.join(os.tmpdir(), "maps-"));
    const store = new MapStore(dir, new RecordingLogger());
    await expect(store.save({ room: "r", cols: 2, rows: 1, cells: ["0t"] })).rejects.toThrow(/only 0 and x/);
  });
});

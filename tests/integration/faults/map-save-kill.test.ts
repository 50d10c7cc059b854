import { spawn, type ChildProcessWithoutNullStreams } from "node:child_process";
import { mkdtemp, readdir, readFile, rm } from "node:fs/promises";
import os from "node:os";
import path from "node:path";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { MapStore, SavedMapSchema } from "../../../server/cleaner/MapStore.js";
import { silentLogger } from "../../../shared/logger.js";
import { buildChild, type ChildBuild } from "../../helpers/childBuild.js";
import { generationMap, generationOf } from "./generationMap.js";
import { eventually } from "../../helpers/eventually.js";
import { seededRandom } from "../../helpers/seededRandom.js";

/**
 * Issue 7, fault "a kill -9 during a map save never leaves a truncated map": a child process saves ever
 * newer maps of a large room with the product's MapStore in a loop; the test kills it with SIGKILL at a
 * seeded random point, KILLS times: in its first or its second save (counted by the child's `saving` lines,
 * so at least every kill of the second kind leaves a newer map, however slow the machine), a random part of
 * a save's time into it, or (every fourth kill) while the save's temp file is on disk. After every kill it reads MAPS_DIR/{room}.json as the cleaner would:
 * it must parse, pass the schema, be one save whole (generationOf), and be the last save the child
 * reported or the one it was writing, never older than what was on disk before.
 */
/**
 * 40 kills in `npm test` (the same proof: kills inside saves and between them, checked at every kill);
 * `npm run test:map-kills` runs the full 200 (MAP_SAVE_KILLS).
 */
const KILLS = Number(process.env.MAP_SAVE_KILLS ?? 40);
if (!Number.isInteger(KILLS) || KILLS < 10) throw new Error("MAP_SAVE_KILLS: must be a whole number ≥ 10");
const SEED = 0x5eed_0007;
const ROOM = "kill-room";
// 600×600 cells: a 365 KB file, so a save (write, fsync, rename, fsync the folder) takes a while
const COLS = 600;
const ROWS = 600;
/** children loading while one runs: a child's start-up (~50-300 ms) is longer than its run */
const WARM = 3;

interface Saver {
  child: ChildProcessWithoutNullStreams;
  /** the last `saved N` it printed, or null */
  lastSaved(): number | null;
  /** how many saves it began (`saving N` lines) */
  began(): number;
  /** resolves once it exited and its output is all read */
  closed: Promise<void>;
}

/** A child loaded and waiting for `go` (so its start-up overlaps the previous child's run). */
function startSaver(entry: string, dir: string): Promise<Saver> {
  const child = spawn(process.execPath, [entry, dir, ROOM, String(COLS), String(ROWS)], {
    stdio: ["pipe", "pipe", "pipe"],
  });
  let out = "";
  let err = "";
  let last: number | null = null;
  let began = 0;
  const closed = new Promise<void>((resolve) => child.once("close", () => resolve()));
  return new Promise((resolve, reject) => {
    child.stderr.on("data", (c: Buffer) => (err += c.toString()));
    child.stdout.on("data", (c: Buffer) => {
      out += c.toString();
      for (const m of out.matchAll(/^saved (\d+)$/gm)) last = Number(m[1]);
      began = out.match(/^saving \d+$/gm)?.length ?? 0;
      if (out.startsWith("ready\n")) resolve({ child, lastSaved: () => last, began: () => began, closed });
    });
    child.once("exit", (code, signal) => {
      if (!out.startsWith("ready\n")) reject(new Error(`saver died at start (${code ?? signal}): ${err}`));
    });
  });
}

/** The map file as the cleaner reads it; throws with the reason when it is not one save, whole. */
async function generationOnDisk(dir: string): Promise<number> {
  const text = await readFile(path.join(dir, `${ROOM}.json`), "utf8");
  const map = SavedMapSchema.parse(JSON.parse(text));
  const gen = generationOf(map);
  if (gen === null) throw new Error("the map on disk mixes saves");
  return gen;
}

const tempsOf = async (dir: string, pid: number) =>
  (await readdir(dir)).filter((n) => n.startsWith(`.${ROOM}.json.${pid}.`));

/**
 * Stop the saver (SIGSTOP) while its temp file is on disk: a save is half done and stays so for the kill.
 * Every fourth kill lands so, however fast or slow the machine: a random point alone may miss every save's
 * window on a busy one. A save that ended between the look and the stop is let go on to the next.
 */
async function freezeMidSave(saver: Saver, dir: string, kill: number): Promise<void> {
  const pid = saver.child.pid ?? -1;
  for (;;) {
    await eventually(
      async () => (await tempsOf(dir, pid)).length > 0,
      `kill ${kill}: a save on disk`,
      120_000,
    );
    saver.child.kill("SIGSTOP");
    if ((await tempsOf(dir, pid)).length > 0) return;
    saver.child.kill("SIGCONT");
  }
}

describe("fault: kill -9 during a map save", () => {
  let build: ChildBuild;
  let dir: string;

  beforeAll(async () => {
    build = await buildChild("tests/integration/faults/mapSaverChild.ts");
    dir = await mkdtemp(path.join(os.tmpdir(), "ddr-map-kill-"));
  });
  afterAll(async () => {
    await build?.remove();
    if (dir) await rm(dir, { recursive: true, force: true });
  });

  it(`always leaves the old map or the new one, whole, over ${KILLS} kills at random points`, async () => {
    const store = new MapStore(dir, silentLogger);
    // how long one save takes here, so the kills spread over a few saves whatever the machine
    const took: number[] = [];
    for (let gen = 1; gen <= 3; gen++) {
      const began = performance.now();
      await store.save(generationMap(ROOM, COLS, ROWS, gen));
      took.push(performance.now() - began);
    }
    const saveMs = took.sort((a, b) => a - b)[1] ?? 10;
    const random = seededRandom(SEED);
    let secondSaves = 0; // kills in the child's second save: its first is whole on disk by then

    let onDisk = 3;
    let midSave = 0; // kills that left the child's temp file: it was writing
    let beforeFirstSave = 0;
    const began = performance.now();
    const warming = Array.from({ length: WARM }, () => startSaver(build.entry, dir));
    for (let kill = 0; kill < KILLS; kill++) {
      const saver = await (warming.shift() as Promise<Saver>);
      warming.push(startSaver(build.entry, dir));
      saver.child.stdin.write(`go ${onDisk}\n`);
      const inSave = random() < 0.5 ? 1 : 2;
      if (inSave === 2) secondSaves++;
      await eventually(() => saver.began() >= inSave, `kill ${kill}: the saver's save ${inSave}`);
      if (kill % 4 === 3) await freezeMidSave(saver, dir, kill);
      // The kill point is random on purpose (real time: where a crash lands); the check below holds for all.
      else await new Promise((resolve) => setTimeout(resolve, random() * saveMs));
      saver.child.kill("SIGKILL");
      await saver.closed;
      const reported = saver.lastSaved();
      if (reported === null) beforeFirstSave++;
      if ((await tempsOf(dir, saver.child.pid ?? -1)).length > 0) midSave++;

      const gen = await generationOnDisk(dir);
      const last = reported ?? onDisk;
      expect([last, last + 1], `kill ${kill}: on disk ${gen}, reported ${reported}`).toContain(gen);
      expect(gen).toBeGreaterThanOrEqual(onDisk);
      onDisk = gen;
    }
    for (const left of await Promise.all(warming)) {
      left.child.kill("SIGKILL");
      await left.closed;
    }
    const seconds = (performance.now() - began) / 1000;

    // The kills did land inside saves (else this test proves nothing: every fourth is made to), and
    // between them.
    expect(midSave).toBeGreaterThanOrEqual(Math.floor(KILLS / 4));
    expect(secondSaves).toBeGreaterThan(KILLS / 4);
    expect(onDisk).toBeGreaterThanOrEqual(3 + secondSaves);
    // A load is what a cleaner does at START: the map is whole, and the dead savers' temp files go.
    expect(generationOf((await store.load(ROOM, COLS, ROWS)) ?? generationMap(ROOM, 1, 1, 0))).toBe(onDisk);
    expect(await readdir(dir)).toEqual([`${ROOM}.json`]);
    // for the report: how the kills fell
    process.stdout.write(
      `map-save-kill: ${KILLS} kills in ${seconds.toFixed(1)} s, save ≈ ${saveMs.toFixed(0)} ms, ` +
        `${midSave} mid-save, ${beforeFirstSave} before the first save, ${onDisk - 3} saves survived\n`,
    );
  }, 240_000);
});

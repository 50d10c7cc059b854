import { mkdir, mkdtemp, readFile, rm, stat, writeFile } from "node:fs/promises";
import { existsSync } from "node:fs";
import os from "node:os";
import path from "node:path";
import { afterAll, afterEach, beforeAll, describe, expect, it } from "vitest";
import { SavedMapSchema } from "../../server/cleaner/MapStore.js";
import {
  LogLines,
  publicScene,
  reqScene,
  startRequirementSystem,
  tilesWith,
  type RequirementSystem,
} from "./support.js";

/**
 * R-Map: save the map (obstacles) only after a complete run, and load it on the next run. Each run is a
 * whole system (the robot back at the start point, as the next day); the runs share one MAPS_DIR. The map
 * holds `x` for obstacles and `0` for everything else (ARCHITECTURE.md §5).
 */
describe("R-Map", () => {
  let mapsDir: string;
  let sys: RequirementSystem | undefined;
  const file = () => path.join(mapsDir, "fixed-8x8.json");
  let firstRun: { bumps: number; obstacles: string[] };

  beforeAll(async () => {
    mapsDir = await mkdtemp(path.join(os.tmpdir(), "ddr-rmap-"));
  });
  afterEach(async () => {
    await sys?.stop();
    sys = undefined;
  });
  afterAll(async () => {
    await rm(mapsDir, { recursive: true, force: true });
  });

  const identity = async (f: string) => {
    const s = await stat(f);
    return { ino: s.ino, mtimeMs: s.mtimeMs, text: await readFile(f, "utf8") };
  };

  it("saves MAPS_DIR/{room}.json after a done run: x where the obstacles are, 0 elsewhere", async () => {
    sys = await startRequirementSystem({ scene: publicScene("fixed-8x8"), mapsDir });
    await sys.ready();
    expect(existsSync(file())).toBe(false);
    const end = await sys.runToEnd();
    expect(end.phase, end.message ?? "").toBe("done");
    const saved = SavedMapSchema.parse(JSON.parse(await readFile(file(), "utf8")));
    expect(saved).toMatchObject({ room: "fixed-8x8", cols: 8, rows: 8 });
    expect(saved.cells.join("")).toMatch(/^[0x]+$/);
    const obstacles = tilesWith(saved.cells, "x");
    expect(obstacles).toEqual(tilesWith(end.map, "x"));
    expect(obstacles.length).toBeGreaterThan(0);
    const truth = sys.truth();
    for (const k of obstacles) {
      const [c, r] = k.split(",").map(Number) as [number, number];
      expect(truth.blocked(c, r), `(${k}) saved as an obstacle`).toBe(true);
    }
    expect(end.bumps).toBeGreaterThan(0);
    firstRun = { bumps: end.bumps, obstacles };
  });

  it("loads it at the next START and avoids the known obstacles from the first move", async () => {
    sys = await startRequirementSystem({ scene: publicScene("fixed-8x8"), mapsDir });
    await sys.ready();
    const end = await sys.runToEnd();
    expect(end.phase, end.message ?? "").toBe("done");
    expect(sys.rec.logged(/^using the saved map: \d+ known obstacle tiles$/)).toHaveLength(1);
    // the first state of the run already shows the saved obstacles
    const first = sys.rec.states.find((s) => s.phase === "cleaning");
    expect(tilesWith(first?.map ?? [], "x")).toEqual(firstRun.obstacles);
    // never into a tile the map knew: every bump (if any) is into a tile the first run had not found
    for (const log of sys.rec.logged(/^bumped into /)) {
      const { col, row } = log.data as { col: number; row: number };
      expect(firstRun.obstacles).not.toContain(`${col},${row}`);
    }
    expect(end.bumps).toBeLessThan(firstRun.bumps);
    expect(sys.truth().cleaned).toBe(56);
  });

  it("saves no map when a run is stopped midway, and leaves the old one as it was", async () => {
    const before = await identity(file());
    sys = await startRequirementSystem({ scene: publicScene("fixed-8x8"), mapsDir });
    await sys.ready();
    expect((await sys.command("start")).status).toBe(202);
    await sys.untilPhase("cleaning");
    await sys.t.runFor(6000);
    expect((await sys.command("stop")).status).toBe(202);
    await sys.untilPhase("stopped");
    await sys.t.runFor(2000);
    expect(await identity(file())).toEqual(before);
  });

  it("renames a corrupt map .corrupt, says so in one log line, and starts from an empty map", async () => {
    await writeFile(file(), '{"room":"fixed-8x8","cols":8,"rows":8,"cells":["00x');
    const logger = new LogLines();
    sys = await startRequirementSystem({ scene: publicScene("fixed-8x8"), mapsDir }, { logger });
    await sys.ready();
    expect((await sys.command("start")).status).toBe(202);
    await sys.untilPhase("cleaning");
    expect(existsSync(`${file()}.corrupt`)).toBe(true);
    expect(existsSync(file())).toBe(false);
    const lines = logger.lines.filter((l) => l.msg.includes("corrupt"));
    expect(lines).toHaveLength(1);
    expect(lines[0]?.msg).toMatch(/^map .*fixed-8x8\.json is corrupt \(.+\); starting from an empty map$/);
    const first = sys.rec.states.find((s) => s.phase === "cleaning");
    expect(tilesWith(first?.map ?? [], "x")).toEqual([]);
    expect(sys.rec.logged(/saved map/)).toEqual([]);
    const end = await sys.untilPhase(["done", "stopped"]);
    expect(end.phase).toBe("done");
    expect(SavedMapSchema.parse(JSON.parse(await readFile(file(), "utf8"))).room).toBe("fixed-8x8");
  });

  // CleanerSettings.useMap: "load the saved map at START and save it after a complete run"
  it("with USE_MAP=false neither loads the saved map nor overwrites it", async () => {
    sys = await startRequirementSystem({ scene: reqScene("room-4x4"), useMap: false });
    const mine = path.join(sys.t.mapsDir, "room-4x4.json");
    const old = { room: "room-4x4", cols: 4, rows: 4, cells: ["0000", "0000", "00x0", "0000"] };
    await mkdir(sys.t.mapsDir, { recursive: true });
    await writeFile(mine, JSON.stringify(old));
    const before = await identity(mine);
    await sys.ready();
    const end = await sys.runToEnd();
    expect(end.phase).toBe("done");
    const first = sys.rec.states.find((s) => s.phase === "cleaning");
    expect(tilesWith(first?.map ?? [], "x")).toEqual([]);
    expect(sys.truth().visited[2]?.[2]).toBe("1");
    expect(await identity(mine)).toEqual(before);
  });
});

import { execFile } from "node:child_process";
import { writeFile, mkdtemp, rm } from "node:fs/promises";
import os from "node:os";
import path from "node:path";
import { promisify } from "node:util";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { runSimulation } from "../../server/tools/runSimulation.js";
import { buildChild, type ChildBuild } from "../helpers/childBuild.js";

const run = promisify(execFile);
const SCENES = "tests/bench/scenes/public";

/** `npm run simulate` as a user runs it: a process of its own, server/cli/simulate.ts built for this file. */
async function simulate(
  cli: ChildBuild,
  args: string[],
): Promise<{ code: number; stdout: string; stderr: string }> {
  try {
    const { stdout, stderr } = await run(process.execPath, [cli.entry, ...args], {
      cwd: path.resolve(import.meta.dirname, "../.."),
    });
    return { code: 0, stdout, stderr };
  } catch (err) {
    const e = err as { code: number; stdout: string; stderr: string };
    return { code: e.code, stdout: e.stdout, stderr: e.stderr };
  }
}

const KEYS = [
  "scene",
  "strategy",
  "outcome",
  "reason",
  "moves",
  "bumps",
  "cells",
  "visitedGrid",
  "map",
  "mapSaved",
  "simTimeMs",
  "wallTimeMs",
  "planner",
];

// Each case starts processes of its own (up to four at once): seconds each idle, a minute at load 20.
describe("npm run simulate", { timeout: 180_000 }, () => {
  let cli: ChildBuild;
  beforeAll(async () => {
    cli = await buildChild("server/cli/simulate.ts");
  });
  afterAll(async () => {
    await cli?.remove();
  });

  it("prints exactly one JSON object of issue 4's shape, the same twice over", async () => {
    const args = ["--scene", `${SCENES}/fixed-8x8.json`, "--strategy", "seed", "--json"];
    const [a, b] = await Promise.all([simulate(cli, args), simulate(cli, args)]);
    expect(a.code, a.stderr).toBe(0);
    expect(b.code, b.stderr).toBe(0);
    expect(a.stdout.trim().split("\n")).toHaveLength(1);
    const ra = JSON.parse(a.stdout) as Record<string, unknown>;
    const rb = JSON.parse(b.stdout) as Record<string, unknown>;
    expect(Object.keys(ra)).toEqual(KEYS);
    expect(Object.keys(ra.moves as object)).toEqual([
      "forward",
      "backward",
      "turnLeft",
      "turnRight",
      "total",
    ]);
    expect(Object.keys(ra.cells as object)).toEqual(["reachable", "cleaned"]);
    expect(Object.keys(ra.planner as object)).toEqual(["calls", "meanMs", "p99Ms", "maxMs"]);
    expect(ra).toMatchObject({
      scene: "fixed-8x8",
      strategy: "seed",
      outcome: "done",
      reason: null,
      mapSaved: true,
    });
    expect(ra.cells).toEqual({ reachable: 56, cleaned: 56 });
    for (const key of ["moves", "bumps", "cells", "visitedGrid", "map", "simTimeMs"])
      expect(rb[key]).toEqual(ra[key]);
  });

  it("refuses bad arguments with the flag's name and exit code 2", async () => {
    const [strategy, unknown, missing, distance] = await Promise.all([
      simulate(cli, ["--scene", `${SCENES}/empty-8x8.json`, "--strategy", "fast"]),
      simulate(cli, ["--scene", `${SCENES}/empty-8x8.json`, "--speed", "2"]),
      simulate(cli, ["--json"]),
      simulate(cli, ["--scene", `${SCENES}/empty-8x8.json`, "--start-distance", "0"]),
    ]);
    expect(strategy).toMatchObject({ code: 2, stdout: "" });
    expect(strategy.stderr).toMatch(/^simulate: --strategy must be default or seed \(got "fast"\)/);
    expect(unknown.code).toBe(2);
    expect(unknown.stderr).toMatch(/--speed/);
    expect(missing.code).toBe(2);
    expect(missing.stderr).toMatch(/^simulate: --scene FILE is required/);
    expect(distance).toMatchObject({ code: 2, stdout: "" });
    expect(distance.stderr).toMatch(
      /^simulate: --start-distance must be a number of tiles > 0 and <= 10 \(got "0"\)/,
    );
  });

  it("--start-distance sets how far sonar1 may see the robot at START ([BR] starts it 2 tiles away)", async () => {
    const br = ["--scene", "sim/scenes/legacy/br-2018.js", "--json"];
    const [near, far] = await Promise.all([
      simulate(cli, br),
      simulate(cli, [...br, "--start-distance", "2"]),
    ]);
    expect(near.code, near.stderr).toBe(0);
    expect(JSON.parse(near.stdout)).toMatchObject({
      outcome: "refused",
      reason: "the robot is not at the start point: sonar1 sees it 2 tiles away, more than 1",
    });
    expect(far.code, far.stderr).toBe(0);
    expect(JSON.parse(far.stdout)).toMatchObject({ outcome: "done", cells: { reachable: 60, cleaned: 60 } });
  });
});

describe("runSimulation", () => {
  it("is deterministic: the same scene gives the same moves and grids, moving obstacles included", async () => {
    const a = await runSimulation({ scene: `${SCENES}/mobile-8x8.json` });
    const b = await runSimulation({ scene: `${SCENES}/mobile-8x8.json` });
    expect(a.outcome).toBe("done");
    expect(a.cells).toEqual({ reachable: 62, cleaned: 62 });
    const same = ({ moves, bumps, cells, visitedGrid, map, simTimeMs, planner }: typeof a) => ({
      moves,
      bumps,
      cells,
      visitedGrid,
      map,
      simTimeMs,
      calls: planner.calls,
    });
    expect(same(b)).toEqual(same(a));
  }, 60_000);

  it("starts from a --map file (no bumps into what it knows) and refuses a map of another room", async () => {
    const dir = await mkdtemp(path.join(os.tmpdir(), "ddr-simulate-test-"));
    try {
      const first = await runSimulation({ scene: `${SCENES}/fixed-8x8.json`, map: { kind: "none" } });
      const cells = first.map.map((row) => row.replace(/[^x]/g, "0"));
      const file = path.join(dir, "fixed.json");
      await writeFile(file, JSON.stringify({ room: "fixed-8x8", cols: 8, rows: 8, cells }));
      const second = await runSimulation({ scene: `${SCENES}/fixed-8x8.json`, map: { kind: "file", file } });
      expect(second.outcome).toBe("done");
      expect(second.bumps).toBeLessThan(first.bumps);
      expect(second.moves.total).toBeLessThan(first.moves.total);
      await expect(
        runSimulation({ scene: `${SCENES}/empty-8x8.json`, map: { kind: "file", file } }),
      ).rejects.toThrow(/is a map of fixed-8x8 8×8, the scene is empty-8x8 8×8/);
    } finally {
      await rm(dir, { recursive: true, force: true });
    }
  }, 60_000);
});

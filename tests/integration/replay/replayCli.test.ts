import { execFile } from "node:child_process";
import { mkdtemp, readFile, rm, writeFile } from "node:fs/promises";
import os from "node:os";
import path from "node:path";
import { promisify } from "node:util";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { buildChild, type ChildBuild } from "../../helpers/childBuild.js";

const run = promisify(execFile);
const ROOT = path.resolve(import.meta.dirname, "../../..");

/** A CLI as a user runs it: a process of its own, built for this file (tests/helpers/childBuild.ts). */
async function cli(
  script: ChildBuild,
  args: string[],
): Promise<{ code: number; stdout: string; stderr: string }> {
  try {
    const { stdout, stderr } = await run(process.execPath, [script.entry, ...args], {
      cwd: ROOT,
    });
    return { code: 0, stdout, stderr };
  } catch (err) {
    const e = err as { code: number; stdout: string; stderr: string };
    return { code: e.code, stdout: e.stdout, stderr: e.stderr };
  }
}

describe("npm run simulate -- --record, npm run replay", () => {
  let dir = "";
  let simulate: ChildBuild;
  let replay: ChildBuild;
  beforeAll(async () => {
    [simulate, replay] = await Promise.all([
      buildChild("server/cli/simulate.ts"),
      buildChild("server/cli/replay.ts"),
    ]);
  });
  afterAll(async () => {
    await Promise.all([simulate?.remove(), replay?.remove()]);
    if (dir) await rm(dir, { recursive: true, force: true });
  });

  it("records a run that replays (exit 0), an edited one diverges (exit 1), a bad file is refused (exit 2)", async () => {
    dir = await mkdtemp(path.join(os.tmpdir(), "ddr-replay-cli-"));
    const file = path.join(dir, "run.json");
    const sim = await cli(simulate, ["--scene", "sim/scenes/mobile-8x8.json", "--record", file, "--json"]);
    expect(sim.code, sim.stderr).toBe(0);
    const result = JSON.parse(sim.stdout) as { moves: unknown; bumps: number };

    const ok = await cli(replay, [file, "--json"]);
    expect(ok.code, ok.stderr).toBe(0);
    const report = JSON.parse(ok.stdout) as { ok: boolean; divergence: unknown; got: { bumps: number } };
    expect(report).toMatchObject({ ok: true, divergence: null, got: { bumps: result.bumps } });

    const data = JSON.parse(await readFile(file, "utf8")) as {
      result: { moves: unknown };
      timeline: Array<{ type: string; t: number; cmd?: { kind: string; ms?: number } }>;
    };
    expect(data.result.moves).toEqual(result.moves);
    const turn = data.timeline.filter((e) => e.type === "command" && e.cmd?.kind === "turnLeft")[3];
    if (!turn?.cmd) throw new Error("too few turns");
    turn.cmd.kind = "turnRight";
    const edited = path.join(dir, "edited.json");
    await writeFile(edited, JSON.stringify(data));
    const bad = await cli(replay, [edited, "--verify"]);
    expect(bad.code).toBe(1);
    expect(bad.stdout).toMatch(
      /^diverges at sim time \d+(\.\d+)? ms\n {2}expected \{.*\}\n {2}got {6}\{.*\}\n$/,
    );
    const at = Number(/sim time ([\d.]+) ms/.exec(bad.stdout)?.[1]);
    expect(at).toBeGreaterThanOrEqual(turn.t);

    const broken = path.join(dir, "broken.json");
    await writeFile(broken, JSON.stringify({ ...data, version: 2, timeline: [{ type: "command", t: -1 }] }));
    const refused = await cli(replay, [broken]);
    expect(refused.code).toBe(2);
    expect(refused.stderr).toContain("version: must be 1");
    expect(refused.stderr).toContain("timeline[0].t: must be >= 0");
    const missing = await cli(replay, []);
    expect(missing.code).toBe(2);
    expect(missing.stderr).toContain("FILE is required");
  }, 180_000);
});

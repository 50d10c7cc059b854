import { readdirSync } from "node:fs";
import { mkdtemp, rm } from "node:fs/promises";
import os from "node:os";
import path from "node:path";
import { afterAll, describe, expect, it } from "vitest";
import type { RunFile } from "../../../shared/runFile.js";
import { parseRunFile } from "../../../server/replay/parseRunFile.js";
import { runSimulation } from "../../../server/tools/runSimulation.js";
import { replayRun } from "../../../sim/RunReplayer.js";
import { startRecordedSystem } from "../../helpers/recordedSystem.js";

const ROOT = path.resolve(import.meta.dirname, "../../..");
const scenesIn = (dir: string) =>
  readdirSync(path.join(ROOT, dir))
    .filter((f) => f.endsWith(".json"))
    .map((f) => path.join(dir, f));
const SCENES = [...scenesIn("sim/scenes"), ...scenesIn("tests/bench/scenes")];
/** The big bench rooms would take minutes to clean: their first minutes of sim time are as good a check. */
const CAP_MS: Record<string, number> = { "furnished-50x50.json": 60_000, "planner-200x200.json": 30_000 };

/** Through JSON and back, as a file is: what a replay elsewhere gets. */
const roundTrip = (file: RunFile): RunFile => parseRunFile(JSON.stringify(file));

describe("a recorded simulation replays exactly", () => {
  it.each(
    SCENES.flatMap((scene) => (["default", "seed"] as const).map((strategy) => [scene, strategy] as const)),
  )(
    "%s, %s strategy",
    async (scene, strategy) => {
      let recording: RunFile | null = null;
      const maxSimMs = CAP_MS[path.basename(scene)];
      const result = await runSimulation({
        scene,
        strategy,
        onRecording: (f) => (recording = f),
        ...(maxSimMs ? { maxSimMs } : {}),
      });
      expect(result.outcome).not.toBe("refused");
      const file = roundTrip(recording as unknown as RunFile);
      // the recording's figures are the run's, as the simulation counted them on MQTT
      expect(file.result.moves).toEqual(result.moves);
      expect(file.result.bumps).toBe(result.bumps);
      expect(file.result.visitedGrid).toEqual(result.visitedGrid);
      expect(file.result.outcome).toBe(result.outcome);
      const replay = replayRun(file);
      expect(replay.divergence).toBeNull();
      expect(replay.got.visitedGrid).toEqual(result.visitedGrid);
      expect(replay.got.bumps).toBe(result.bumps);
      expect(replay.got.finalPose).toEqual(file.result.finalPose);
    },
    300_000,
  );
});

describe("a recording edited by one command", () => {
  it("diverges, and verify names the first differing event and its sim time", async () => {
    let recording: RunFile | null = null;
    await runSimulation({ scene: "sim/scenes/furnished-10x10.json", onRecording: (f) => (recording = f) });
    const file = roundTrip(recording as unknown as RunFile);
    const forwards = file.timeline.filter((e) => e.type === "command" && e.cmd.kind === "forward");
    const edited = forwards[20];
    if (edited?.type !== "command" || edited.cmd.kind !== "forward") throw new Error("too few moves");
    const ms = edited.cmd.ms;
    edited.cmd.ms = Math.round(ms / 2);
    const replay = replayRun(file);
    expect(replay.ok).toBe(false);
    const d = replay.divergence;
    expect(d).not.toBeNull();
    // the shorter move ends earlier than the recording's: that moveDone (or a sonar report on the way) is the
    // first difference, after the edited command and no later than the recorded end of that move
    expect(d?.simTimeMs).toBeGreaterThanOrEqual(edited.t);
    expect(d?.simTimeMs).toBeLessThanOrEqual(edited.t + ms);
    expect(d?.got).not.toEqual(d?.expected);
    // and the untouched recording still replays
    edited.cmd.ms = ms;
    expect(replayRun(file).ok).toBe(true);
  }, 120_000);
});

describe("STOP, carry-back and START in the middle", () => {
  const dirs: string[] = [];
  afterAll(async () => {
    for (const d of dirs) await rm(d, { recursive: true, force: true });
  });

  it.each(["default", "seed"] as const)(
    "each run of the %s strategy, recorded, replays exactly",
    async (strategy) => {
      const root = await mkdtemp(path.join(os.tmpdir(), "ddr-replay-"));
      dirs.push(root);
      const { system, recorder, files, driver, now, command } = await startRecordedSystem(root, strategy);
      try {
        const sim = system.sim;
        if (!sim) throw new Error("no sim");
        await command("start", 1);
        await driver.runUntil(() => (now()?.moves ?? 0) >= 25, { what: "25 moves" });
        await command("stop", 1);
        await driver.runUntil(() => now()?.phase === "stopped", { what: "stopped" });
        sim.carryBack();
        await driver.runUntil(() => now()?.conditions.sonar1 != null, { what: "sonar1 seeing the robot" });
        await command("start", 2);
        // a stretch, then STOP again: the replay's business is the world, whatever the cleaner makes of it
        await driver.runUntil(() => (now()?.moves ?? 0) >= 30, { what: "30 moves of the second run" });
        await command("stop", 2);
        await driver.runUntil(() => now()?.phase === "stopped", { what: "stopped again" });
        await driver.settle();
        await recorder.stop();
        expect(files.map((f) => f.result.outcome)).toEqual(["stopped", "stopped"]);
        const second = roundTrip(files[1] as RunFile);
        // each recording begins at its START, from the world as it rests there: the second from the room the
        // carry-back began anew, not from the first run's start, and without the first run in it
        expect(second.world?.base.t).toBe(second.result.startT);
        expect(second.timeline.some((e) => e.type === "carryBack")).toBe(false);
        expect(second.timeline.filter((e) => e.type === "start")).toHaveLength(1);
        for (const f of files) {
          const replay = replayRun(roundTrip(f));
          expect(replay.divergence).toBeNull();
          expect(replay.got.visitedGrid).toEqual(f.result.visitedGrid);
        }
        expect(second.result.visitedGrid).toEqual(sim.world.visitedGrid());
      } finally {
        await system.stop();
      }
    },
    300_000,
  );
});

import { mkdtemp, rm, writeFile } from "node:fs/promises";
import os from "node:os";
import path from "node:path";
import type { Logger } from "../../shared/logger.js";
import type { Scene } from "../../shared/scene.js";
import { ReasonSchema } from "../../shared/messages.js";
import type { RunFile } from "../../shared/runFile.js";
import type { RunHistory } from "../console/RunHistory.js";
import { HttpError } from "../console/errors.js";
import { runSimulation, type SimulationResult } from "../tools/runSimulation.js";
import type { RecordingStore } from "./RecordingStore.js";

export type Strategy = "default" | "seed";

export interface StrategyComparerOptions {
  history: RunHistory;
  store: RecordingStore;
  /** the room of an id as the library has it now (built-in or an admin's; RoomLibrary.get), or null */
  rooms: { get(id: string): Scene | null };
  /** the robot the comparison runs are listed under (never driven: they run in a sim of their own) */
  robotId: string;
  /** wall-clock ms (epoch), for the recordings' recordedAt */
  wallNow: () => number;
  logger: Logger;
}

/**
 * "Compare strategies" (POST /api/rooms/{id}/compare): each strategy cleans the room once in a whole system
 * of its own, in this process on a virtual clock (server/tools/runSimulation.ts), recorded, one after the
 * other; the live robot is never touched. The history rows exist (running) as soon as the request is
 * accepted, so the browser can follow them; one comparison at a time (they take a CPU core each).
 */
export class StrategyComparer {
  private busy: Promise<void> | null = null;

  constructor(private readonly opts: StrategyComparerOptions) {}

  compare(room: string, strategies: readonly Strategy[], user: string): number[] {
    if (this.busy)
      throw new HttpError(409, "a comparison is running already; try again when it has finished");
    const scene = this.opts.rooms.get(room);
    if (!scene) throw new HttpError(404, `no room ${room}`);
    const runs = strategies.map((strategy) => ({
      strategy,
      ...this.opts.history.addRun({
        robot: this.opts.robotId,
        room,
        user,
        source: "compare",
        outcome: "running",
        reason: null,
        message: `simulated comparison: ${strategy} strategy`,
        coverage: 0,
        durationMs: null,
        moves: 0,
        bumps: 0,
      }),
    }));
    const work = (async () => {
      for (const run of runs) await this.simulate(scene, room, run, user);
    })().finally(() => (this.busy = null));
    this.busy = work;
    return runs.map((r) => r.id);
  }

  /** Wait for the comparison in progress (the console's stop). */
  async idle(): Promise<void> {
    await this.busy;
  }

  private async simulate(
    scene: Scene,
    room: string,
    run: { strategy: Strategy; id: number; recording: string },
    user: string,
  ): Promise<void> {
    const message = `simulated comparison: ${run.strategy} strategy`;
    // the simulation reads its room from a file: the library's scene as it is at the request, in a file of
    // its own (an admin editing the room meanwhile changes nothing in the comparison)
    const dir = await mkdtemp(path.join(os.tmpdir(), "ddr-compare-"));
    try {
      const sceneFile = path.join(dir, `${room}.json`);
      await writeFile(sceneFile, JSON.stringify(scene));
      let file: RunFile | null = null;
      const result: SimulationResult = await runSimulation({
        scene: sceneFile,
        strategy: run.strategy,
        onRecording: (f) => (file = f),
        wallNow: this.opts.wallNow,
      });
      const recorded = file as RunFile | null;
      if (recorded) await this.opts.store.save(run.recording, { ...recorded, robot: this.opts.robotId });
      const { reachable, cleaned } = result.cells;
      this.opts.history.finishRun(run.id, {
        robot: this.opts.robotId,
        room,
        user,
        source: "compare",
        outcome:
          result.outcome === "done" ? "done" : result.outcome === "stopped" ? "stopped" : "interrupted",
        reason: result.outcome === "stopped" ? (ReasonSchema.safeParse(result.reason).data ?? null) : null,
        message:
          result.outcome === "done" || result.outcome === "stopped"
            ? message
            : `${message}: ${result.reason ?? ""}`,
        coverage: reachable > 0 ? cleaned / reachable : 0,
        durationMs: result.simTimeMs,
        moves: result.moves.total,
        bumps: result.bumps,
      });
    } catch (err) {
      this.opts.logger.error(
        { room, strategy: run.strategy, err: (err as Error).message },
        "comparison run failed",
      );
      this.opts.history.finishRun(run.id, {
        robot: this.opts.robotId,
        room,
        user,
        source: "compare",
        outcome: "interrupted",
        reason: null,
        message: `${message}: failed (${(err as Error).message.slice(0, 200)})`,
        coverage: 0,
        durationMs: null,
        moves: 0,
        bumps: 0,
      });
    } finally {
      await rm(dir, { recursive: true, force: true });
    }
  }
}

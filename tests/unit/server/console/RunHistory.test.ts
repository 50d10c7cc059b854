import { describe, expect, it } from "vitest";
import { silentLogger } from "../../../../shared/logger.js";
import type { RobotState } from "../../../../shared/state.js";
import { openConsoleDatabase } from "../../../../server/console/ConsoleDatabase.js";
import { RunHistory } from "../../../../server/console/RunHistory.js";

function state(patch: Partial<RobotState>): RobotState {
  return {
    robot: "ddr",
    room: "empty-8x8",
    phase: "idle",
    reason: null,
    message: null,
    progress: 0,
    moves: 0,
    bumps: 0,
    user: "alice",
    startedAt: null,
    endedAt: null,
    ts: 0,
    ...patch,
  } as RobotState;
}

describe("RunHistory", () => {
  it("records a run from its first cleaning state to its stop, with the stop's figures", () => {
    let wall = 1_000_000;
    const history = new RunHistory(openConsoleDatabase(":memory:"), () => wall, silentLogger);
    history.observe(state({ phase: "idle" }));
    history.observe(state({ phase: "cleaning", startedAt: 50, ts: 50 }));
    wall += 5000;
    history.observe(
      state({ phase: "cleaning", startedAt: 50, progress: 0.4, moves: 12, bumps: 1, ts: 4000 }),
    );
    expect(history.list()).toMatchObject([{ outcome: "running", startedAt: 1_000_000, endedAt: null }]);
    wall += 1000;
    history.observe(
      state({
        phase: "stopped",
        reason: "temperature",
        message: "temperature 26.1 °C is above 25.0 °C",
        startedAt: 50,
        endedAt: 5050,
        progress: 0.45,
        moves: 14,
        bumps: 1,
      }),
    );
    history.observe(state({ phase: "stopped", startedAt: 50, endedAt: 5050 })); // repeated: nothing new
    expect(history.list()).toEqual([
      {
        id: 1,
        robot: "ddr",
        room: "empty-8x8",
        user: "alice",
        startedAt: 1_000_000,
        endedAt: 1_006_000,
        outcome: "stopped",
        reason: "temperature",
        message: "temperature 26.1 °C is above 25.0 °C",
        coverage: 0.45,
        durationMs: 5000,
        moves: 14,
        bumps: 1,
        source: "robot",
        recorded: false,
      },
    ]);
  });

  it("closes a run the console saw no end of as interrupted, with the last figures, also after a restart", () => {
    const db = openConsoleDatabase(":memory:");
    const first = new RunHistory(db, () => 10, silentLogger);
    first.observe(state({ phase: "cleaning", startedAt: 0, progress: 0.2, moves: 5, ts: 0 }));
    first.observe(state({ phase: "cleaning", startedAt: 0, progress: 0.3, moves: 7, ts: 3000 }));
    // The console restarts (a new RunHistory on the same file) and the cleaner comes back idle.
    const again = new RunHistory(db, () => 20, silentLogger);
    again.observe(state({ phase: "idle" }));
    expect(again.list()).toMatchObject([{ outcome: "interrupted", endedAt: 20, coverage: 0.2, moves: 5 }]);

    // In one process: a new START while the old run looked open closes the old one first.
    again.observe(state({ phase: "cleaning", startedAt: 100, ts: 100 }));
    again.observe(state({ phase: "cleaning", startedAt: 100, progress: 0.5, moves: 9, ts: 2100 }));
    again.observe(state({ phase: "cleaning", startedAt: 9000, ts: 9000 }));
    const [newest, older] = again.list();
    expect(newest).toMatchObject({ outcome: "running" });
    expect(older).toMatchObject({ outcome: "interrupted", coverage: 0.5, moves: 9, durationMs: 2000 });
  });

  it("lists newest first, per robot, within the limit", () => {
    const history = new RunHistory(openConsoleDatabase(":memory:"), () => 0, silentLogger);
    for (let i = 0; i < 3; i++) {
      history.observe(state({ phase: "cleaning", startedAt: i * 100 }));
      history.observe(state({ phase: "done", startedAt: i * 100, endedAt: i * 100 + 50, progress: 1 }));
    }
    history.observe(state({ robot: "ddr-2", phase: "cleaning", startedAt: 5 }));
    expect(history.list({ limit: 2 }).map((r) => r.id)).toEqual([4, 3]);
    expect(history.list({ robot: "ddr" }).map((r) => [r.id, r.outcome, r.durationMs])).toEqual([
      [3, "done", 50],
      [2, "done", 50],
      [1, "done", 50],
    ]);
  });
});

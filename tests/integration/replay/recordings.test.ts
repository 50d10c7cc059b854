import { afterEach, describe, expect, it } from "vitest";
import type { HistoryReply, RunRecord } from "../../../shared/api.js";
import type { RunFile } from "../../../shared/runFile.js";
import { parseRunFile } from "../../../server/replay/parseRunFile.js";
import { replayRun } from "../../../sim/RunReplayer.js";
import { eventually } from "../../helpers/eventually.js";
import { startTestSystem, TEST_PASSWORD, type TestSystem } from "../../helpers/testSystem.js";
import { onTileCentre, SOAK_SCENE, sonar1Sees } from "../../soak/soak.js";

/**
 * Recordings over REST on the whole system: a robot's run is recorded with its history row, served, verified
 * by re-simulation, exported and imported into another installation, and strategies are compared in
 * simulations of their own.
 */
describe("recordings (REST)", () => {
  const systems: TestSystem[] = [];
  afterEach(async () => {
    for (const s of systems.splice(0)) await s.stop();
  });

  const boot = async () => {
    // the lamp is not under test here: it blinks every 5 s, not 500 ms (R-BlinkHue tests that), which spares
    // the run hundreds of lamp messages and Hue requests
    const sys = await startTestSystem({ blinkMs: 5000 });
    systems.push(sys);
    expect((await sys.api.login("admin", TEST_PASSWORD)).status).toBe(200);
    return sys;
  };
  const runs = async (sys: TestSystem): Promise<RunRecord[]> =>
    (await sys.api.json<HistoryReply>("GET", "/api/history")).body.runs;

  it("records a run with its history row; serves, verifies, exports and imports it elsewhere", async () => {
    const sys = await boot();
    await sys.runUntil(() => sys.latest().conditions.sonar1 !== null, { what: "sonar1" });
    expect((await sys.api.json("POST", "/api/robots/ddr/start")).status).toBe(202);
    await sys.runUntil(() => sys.latest().phase === "done", { maxSimMs: 30 * 60_000, what: "done" });
    await eventually(async () => (await runs(sys))[0]?.recorded === true, "the run's recording");
    const [run] = await runs(sys);
    if (!run) throw new Error("no run");
    expect(run).toMatchObject({ outcome: "done", source: "robot", recorded: true });

    const got = await sys.api.request("GET", `/api/history/${run.id}/recording`);
    expect(got.status).toBe(200);
    expect(got.headers.get("content-type")).toMatch(/^application\/json/);
    const text = await got.text();
    const file = parseRunFile(text);
    expect(file).toMatchObject({ format: "ddr-run", version: 1, kind: "simulated", robot: "ddr" });
    expect(file.scene.name).toBe("empty-8x8");
    // the recording's figures are the history's, which the console took from the cleaner's state
    expect(file.result.moves.total).toBe(run.moves);
    expect(file.result.bumps).toBe(run.bumps);
    expect(file.result.outcome).toBe("done");
    expect(replayRun(file).ok).toBe(true);
    expect((await sys.api.json("POST", `/api/recordings/${run.id}/verify`)).body).toEqual({ ok: true });
    expect((await sys.api.request("GET", "/api/history/999/recording")).status).toBe(404);
    expect((await sys.api.request("POST", "/api/recordings/999/verify")).status).toBe(404);

    // another installation, a fresh data dir: import the export, and it replays the same there
    const other = await boot();
    const imported = await other.api.json<{ runId: number }>("POST", "/api/recordings", JSON.parse(text));
    expect(imported.status).toBe(201);
    const id = imported.body.runId;
    expect((await other.api.json("POST", `/api/recordings/${id}/verify`)).body).toEqual({ ok: true });
    const again = await other.api.request("GET", `/api/history/${id}/recording`);
    expect(parseRunFile(await again.text())).toEqual(file);
    expect((await runs(other))[0]).toMatchObject({
      id,
      source: "import",
      recorded: true,
      outcome: "done",
      moves: run.moves,
      bumps: run.bumps,
      coverage: 1,
    });

    // an edited recording is imported as it is, and verify names where it diverges
    const edited = JSON.parse(text) as RunFile;
    const turn = edited.timeline.find((e) => e.type === "command" && e.cmd.kind === "turnLeft");
    if (turn?.type !== "command" || turn.cmd.kind !== "turnLeft") throw new Error("no turn");
    turn.cmd.ms += 100;
    const bad = await other.api.json<{ runId: number }>("POST", "/api/recordings", edited);
    expect(bad.status).toBe(201);
    const verdict = await other.api.json<{
      ok: boolean;
      divergence: { simTimeMs: number; expected: unknown; got: unknown };
    }>("POST", `/api/recordings/${bad.body.runId}/verify`);
    expect(verdict.body.ok).toBe(false);
    expect(Object.keys(verdict.body.divergence)).toEqual(["simTimeMs", "expected", "got"]);
    expect(verdict.body.divergence.simTimeMs).toBeGreaterThanOrEqual(turn.t);

    // bad files change nothing and say what is wrong
    const before = (await runs(other)).length;
    const wrong = await other.api.json<{ error: string }>("POST", "/api/recordings", { ...file, version: 2 });
    expect(wrong.status).toBe(400);
    expect(wrong.body.error).toContain("version: must be 1");
    const badScene = await other.api.json<{ error: string }>("POST", "/api/recordings", {
      ...file,
      scene: { ...file.scene, robot: { col: 99, row: 0, facing: "s" } },
    });
    expect(badScene.status).toBe(400);
    expect(badScene.body.error).toContain("scene: robot: must be inside");
    expect((await runs(other)).length).toBe(before);
  });

  it("records each of runs stopped one after another on its own, from its START", async () => {
    // the soak's hallway: the robot stays in sonar1's beam along row 0, so a STOP there allows the next START
    const sys = await startTestSystem({ scene: SOAK_SCENE, startDistance: 12, blinkMs: 5000 });
    systems.push(sys);
    expect((await sys.api.login("admin", TEST_PASSWORD)).status).toBe(200);
    const sim = sys.system.sim;
    if (!sim) throw new Error("no sim");
    await sys.runUntil(() => sys.latest().conditions.sonar1 !== null, { what: "sonar1" });
    for (let i = 0; i < 3; i++) {
      expect((await sys.api.json("POST", "/api/robots/ddr/start")).status).toBe(202);
      const from = sys.clock.now();
      await sys.runUntil(() => sys.clock.now() - from >= 3000 && onTileCentre(sim) && sonar1Sees(sim), {
        what: `run ${i + 1} on a tile in sonar1's beam`,
      });
      expect((await sys.api.json("POST", "/api/robots/ddr/stop")).status).toBe(202);
      await sys.runUntil(() => sys.latest().phase === "stopped", { what: `run ${i + 1} stopped` });
    }
    await eventually(
      async () => (await runs(sys)).filter((r) => r.recorded).length === 3,
      "the three runs' recordings",
    );
    for (const run of await runs(sys)) {
      const file = parseRunFile(
        await (await sys.api.request("GET", `/api/history/${run.id}/recording`)).text(),
      );
      // before, a run given no carry-back kept the base of the first: its file held every run since boot
      expect(file.timeline.filter((e) => e.type === "start")).toHaveLength(1);
      expect(file.world?.base.t).toBe(file.result.startT);
      // the STOP's halt is in the recording, and counted as no move there nor in the history (it was in the
      // history until 18 Dec 2026, one more than the replay showed)
      expect(file.timeline.filter((e) => e.type === "command" && e.cmd.kind === "halt")).toHaveLength(1);
      expect(file.result.moves.total).toBe(run.moves);
      expect(replayRun(file).ok).toBe(true);
    }
  });

  it("compares on a room an admin saved in the room library, not only on the built-in scenes", async () => {
    const sys = await boot();
    const room = {
      name: "admin-nook",
      room: { cols: 4, rows: 3 },
      robot: { col: 0, row: 0, facing: "e" },
      staticObstacles: [{ name: "stool", x: 2, y: 1, w: 1, h: 1 }],
    };
    expect((await sys.api.json("POST", "/api/rooms", room)).status).toBe(201);
    const res = await sys.api.json<{ runIds: number[] }>("POST", "/api/rooms/admin-nook/compare", {
      strategies: ["default"],
    });
    expect(res.status).toBe(202);
    const [id] = res.body.runIds;
    await eventually(
      async () => (await runs(sys)).some((r) => r.id === id && r.recorded && r.outcome !== "running"),
      "the comparison run recorded",
      120_000,
    );
    const run = (await runs(sys)).find((r) => r.id === id);
    expect(run).toMatchObject({ room: "admin-nook", outcome: "done", coverage: 1 });
    const file = parseRunFile(await (await sys.api.request("GET", `/api/history/${id}/recording`)).text());
    expect(file.scene.name).toBe("admin-nook");
    expect(file.scene.staticObstacles.map((o) => o.name)).toEqual(["stool"]);
    expect((await sys.api.json("POST", `/api/recordings/${id}/verify`)).body).toEqual({ ok: true });
  }, 180_000);

  it("compares strategies on a room in simulations of their own, never moving the robot", async () => {
    const sys = await boot();
    const before = sys.latest();
    const bad = await sys.api.json<{ error: string }>("POST", "/api/rooms/empty-8x8/compare", {
      strategies: ["fast"],
    });
    expect(bad.status).toBe(400);
    expect(bad.body.error).toMatch(/^strategies\[0\]: must be default or seed/);
    expect(
      (await sys.api.json("POST", "/api/rooms/no-such-room/compare", { strategies: ["seed"] })).status,
    ).toBe(404);

    const res = await sys.api.json<{ runIds: number[] }>("POST", "/api/rooms/empty-8x8/compare", {
      strategies: ["seed", "default"],
    });
    expect(res.status).toBe(202);
    expect(res.body.runIds).toHaveLength(2);
    const busy = await sys.api.json("POST", "/api/rooms/empty-8x8/compare", { strategies: ["seed"] });
    expect(busy.status).toBe(409);
    await eventually(
      async () =>
        (await runs(sys)).filter((r) => r.source === "compare" && r.recorded && r.outcome !== "running")
          .length === 2,
      "both comparison runs recorded",
      240_000,
    );
    const compared = (await runs(sys)).filter((r) => res.body.runIds.includes(r.id));
    expect(compared.map((r) => r.outcome)).toEqual(["done", "done"]);
    for (const r of compared) {
      expect(r.coverage).toBe(1);
      expect(r.moves).toBeGreaterThan(40);
      expect((await sys.api.json("POST", `/api/recordings/${r.id}/verify`)).body).toEqual({ ok: true });
      const file = parseRunFile(
        await (await sys.api.request("GET", `/api/history/${r.id}/recording`)).text(),
      );
      expect(file.result.moves.total).toBe(r.moves);
    }
    const strategies = await Promise.all(
      compared.map(
        async (r) =>
          parseRunFile(await (await sys.api.request("GET", `/api/history/${r.id}/recording`)).text())
            .strategy,
      ),
    );
    expect(strategies.sort()).toEqual(["default", "seed"]);
    // the live robot stayed where it was, idle
    await sys.settle();
    expect(sys.latest()).toMatchObject({ phase: before.phase, moves: before.moves, pose: before.pose });
  }, 300_000);
});

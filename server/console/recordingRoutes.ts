import express from "express";
import { z } from "zod";
import type { PublicUser } from "../../shared/api.js";
import { RunFileSchema } from "../../shared/runFile.js";
import { parseScene, ROOM_ID_RE, type Scene } from "../../shared/scene.js";
import { replayRun, ReplayError } from "../../sim/RunReplayer.js";
import { parseRunFile, RunFileError } from "../replay/parseRunFile.js";
import type { RecordingStore } from "../replay/RecordingStore.js";
import type { StrategyComparer } from "../replay/StrategyComparer.js";
import { countCleaned, reachableTiles } from "../tools/groundTruth.js";
import type { ApiRegistry } from "./ApiRegistry.js";
import { HttpError, parseBody } from "./errors.js";
import type { RunHistory } from "./RunHistory.js";

export interface RecordingRoutesDeps {
  history: RunHistory;
  store: RecordingStore;
  comparer: StrategyComparer;
}

/** A run file's largest body (a long live run at 50 ms ticks is a few MB). */
export const RUN_FILE_BODY_LIMIT = "64mb";
export const RECORDINGS_PATH = "/api/recordings";

const runIdParam = { runId: { description: "the run's id (GET /api/history)", pattern: "^[0-9]{1,12}$" } };
const roomParam = {
  id: {
    description: "the room's id (GET /api/rooms: a built-in room or an admin's)",
    pattern: "^[a-z0-9-]{1,40}$",
  },
};

const DivergenceSchema = z
  .object({ simTimeMs: z.number(), expected: z.unknown(), got: z.unknown() })
  .strict()
  .describe("where the replay first differs: the recording's event (expected) and the replay's (got)");
const VerifyReplySchema = z.union([
  z.object({ ok: z.literal(true) }).strict(),
  z.object({ ok: z.literal(false), divergence: DivergenceSchema }).strict(),
]);
const ImportReplySchema = z.object({ runId: z.number().int() }).strict();
const CompareBodySchema = z
  .object({
    strategies: z
      .array(z.enum(["default", "seed"], { error: "must be default or seed" }))
      .min(1, "must name at least one strategy")
      .max(2, "must name at most two strategies"),
  })
  .strict();
const CompareReplySchema = z.object({ runIds: z.array(z.number().int()) }).strict();

function runIdOf(raw: unknown): number {
  const s = typeof raw === "string" ? raw : "";
  if (!/^[0-9]{1,12}$/.test(s)) throw new HttpError(400, "runId must be a whole number");
  return Number(s);
}

/**
 * Recordings (docs/replay.md): a run's file, importing one, verifying one by re-simulation, and comparing
 * strategies on a room in simulations of their own.
 */
export function recordingRoutes(api: ApiRegistry, given: RecordingRoutesDeps | null): void {
  // RECORDINGS_KEEP=0: the routes exist (one API whatever the config) and say why there is nothing
  const on = (): RecordingRoutesDeps => {
    if (!given) throw new HttpError(404, "recordings are off (RECORDINGS_KEEP=0)");
    return given;
  };
  const fileOf = async (raw: unknown): Promise<string> => {
    const deps = on();
    const id = runIdOf(raw);
    const row = deps.history.get(id);
    if (!row) throw new HttpError(404, `no run ${id}`);
    const text = row.recording ? await deps.store.read(row.recording) : null;
    if (text === null) throw new HttpError(404, `run ${id} has no recording`);
    return text;
  };

  api.route(
    {
      method: "get",
      path: "/history/:runId/recording",
      tag: "history",
      summary: "The run's recording: the run file (docs/replay.md), to download or replay",
      access: "user",
      params: runIdParam,
      responses: {
        200: { description: "the run file", schema: RunFileSchema },
        404: { description: "no such run, or it has no recording (never recorded, or pruned)" },
      },
    },
    async (req, res) => {
      const text = await fileOf(req.params.runId);
      res.type("application/json").send(text);
    },
  );

  api.route(
    {
      method: "post",
      path: "/recordings",
      tag: "history",
      summary: "Import a run file (exported elsewhere): it becomes a run of the history, to replay here",
      access: "admin",
      body: RunFileSchema,
      responses: { 201: { description: "imported", schema: ImportReplySchema } },
    },
    async (req, res) => {
      if (req.body === undefined)
        throw new HttpError(400, "a JSON body is required (Content-Type: application/json)");
      let file;
      try {
        on();
        file = parseRunFile(req.body);
      } catch (err) {
        if (err instanceof RunFileError) throw new HttpError(400, err.message);
        throw err;
      }
      const r = file.result;
      const deps = on();
      const { id, recording } = deps.history.addRun({
        robot: file.robot,
        room: file.scene.name,
        user: (req.user as PublicUser).name,
        source: "import",
        outcome: r.outcome === "done" || r.outcome === "stopped" ? r.outcome : "interrupted",
        reason: null,
        message: `imported run file (${file.kind}, ${file.strategy} strategy${r.reason ? `, ${r.reason}` : ""})`,
        coverage: coverageOf(r.visitedGrid, parseScene(file.scene)),
        durationMs: Math.max(0, r.endT - r.startT),
        moves: r.moves.total,
        bumps: r.bumps,
      });
      await deps.store.save(recording, file);
      res.status(201).json({ runId: id });
    },
    // A run file is bigger than the console's 16 kB bodies: parsed here, after the admin check.
    [express.json({ limit: RUN_FILE_BODY_LIMIT })],
  );

  api.route(
    {
      method: "post",
      path: "/recordings/:runId/verify",
      tag: "history",
      summary: "Re-simulate the run's recording and compare it with what the recording says happened",
      access: "user",
      params: runIdParam,
      responses: {
        200: { description: "ok, or the first divergence", schema: VerifyReplySchema },
        404: { description: "no such run, or it has no recording" },
        409: { description: "a physical robot's run: played back, never re-simulated" },
      },
    },
    async (req, res) => {
      const text = await fileOf(req.params.runId);
      let report;
      try {
        report = replayRun(parseRunFile(text));
      } catch (err) {
        if (err instanceof ReplayError) throw new HttpError(409, err.message);
        if (err instanceof RunFileError)
          throw new HttpError(409, `the stored recording is not valid: ${err.message}`);
        throw err;
      }
      res.json(report.divergence ? { ok: false, divergence: report.divergence } : { ok: true });
    },
  );

  api.route(
    {
      method: "post",
      path: "/rooms/:id/compare",
      tag: "history",
      summary:
        "Clean the room once per strategy in simulations of their own (never the live robot), recorded; follow the runs in GET /api/history",
      access: "user",
      params: roomParam,
      body: CompareBodySchema,
      responses: {
        202: { description: "the runs begin", schema: CompareReplySchema },
        404: { description: "no such room" },
        409: { description: "a comparison is running already" },
      },
    },
    (req, res) => {
      const room = typeof req.params.id === "string" ? req.params.id : "";
      if (!ROOM_ID_RE.test(room)) throw new HttpError(400, "room id must match ^[a-z0-9-]{1,40}$");
      const body = parseBody(CompareBodySchema, req.body);
      const runIds = on().comparer.compare(room, body.strategies, (req.user as PublicUser).name);
      res.status(202).json({ runIds });
    },
  );
}

/** Share of the reachable tiles the robot entered (ground truth), as an imported run's coverage. */
function coverageOf(visited: readonly string[], scene: Scene): number {
  const reachable = reachableTiles(scene);
  return reachable.count > 0 ? countCleaned(reachable.rows, visited) / reachable.count : 0;
}

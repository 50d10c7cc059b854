import { z } from "zod";
import { HistoryReplySchema } from "../../shared/api.js";
import { robotIdSchema } from "../../shared/messages.js";
import type { ApiRegistry } from "./ApiRegistry.js";
import { parseQuery } from "./errors.js";
import type { RunHistory } from "./RunHistory.js";

const HistoryQuerySchema = z
  .object({
    robot: robotIdSchema.optional().describe("only this robot's runs"),
    limit: z.coerce
      .number({ error: "must be a number" })
      .int("must be a whole number")
      .min(1, "must be at least 1")
      .max(500, "must be at most 500")
      .optional()
      .describe("how many runs, newest first (default 50)"),
  })
  .strict();

/** GET /api/history: the recorded cleaning runs. */
export function historyRoutes(api: ApiRegistry, deps: { history: RunHistory }): void {
  api.route(
    {
      method: "get",
      path: "/history",
      tag: "history",
      summary: "The cleaning runs: start, end, user, outcome, reason, coverage, duration, moves, bumps",
      access: "user",
      query: HistoryQuerySchema,
      responses: { 200: { description: "newest first", schema: HistoryReplySchema } },
    },
    (req, res) => {
      const query = parseQuery(HistoryQuerySchema, req.query);
      res.json({ runs: deps.history.list(query) });
    },
  );
}

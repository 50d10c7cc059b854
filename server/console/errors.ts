import type { ErrorRequestHandler, RequestHandler } from "express";
import type { z } from "zod";
import type { Logger } from "../../shared/logger.js";
import { describeZodError } from "../../shared/validation.js";

/** An error with the HTTP status and the sentence the client should see. */
export class HttpError extends Error {
  constructor(
    readonly status: number,
    message: string,
    readonly body: Record<string, unknown> = {},
  ) {
    super(message);
    this.name = "HttpError";
  }
}

/** Validate a request body; a 400 names the field and the reason (`value: must be a number`). */
export function parseBody<T>(schema: z.ZodType<T>, body: unknown): T {
  const result = schema.safeParse(body);
  if (!result.success) throw new HttpError(400, describeZodError(result.error));
  return result.data;
}

/** Validate a query string the same way (`limit: must be at most 500`). */
export function parseQuery<T>(schema: z.ZodType<T>, query: unknown): T {
  return parseBody(schema, query);
}

export const notFound: RequestHandler = (req, _res, next) => {
  next(new HttpError(404, `no route ${req.method} ${req.path}`));
};

/** The one error middleware: client errors keep their sentence, anything else is a 500 without a stack. */
export function errorHandler(logger: Logger): ErrorRequestHandler {
  return (err: unknown, req, res, _next) => {
    if (err instanceof HttpError) {
      res.status(err.status).json({ error: err.message, ...err.body });
      return;
    }
    const e = err as { type?: string; status?: number; message?: string };
    if (e.type === "entity.parse.failed") {
      res.status(400).json({ error: "the body is not valid JSON" });
      return;
    }
    if (e.type === "entity.too.large") {
      res.status(413).json({ error: "the body is too large" });
      return;
    }
    logger.error({ err: (err as Error).stack, path: req.path }, "request failed");
    res.status(500).json({ error: "internal error" });
  };
}

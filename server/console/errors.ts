import type { ErrorRequestHandler, RequestHandler } from "express";
import type { z } from "zod";
import type { Logger } from "../../shared/logger.js";
import { rejectedInput } from "../../shared/rejectedInput.js";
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
  // Express leaves the body undefined when no parser took it: none was sent, or not as JSON.
  if (body === undefined)
    throw new HttpError(400, "a JSON body is required (Content-Type: application/json)");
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

/** Answers that mean the input itself was bad (counted in /api/health), not who sent it or when. */
const BAD_INPUT = new Set([400, 413, 415]);

/** The one error middleware: client errors keep their sentence, anything else is a 500 without a stack. */
export function errorHandler(logger: Logger): ErrorRequestHandler {
  return (err: unknown, req, res, _next) => {
    const answer = (status: number, body: Record<string, unknown>) => {
      if (BAD_INPUT.has(status)) rejectedInput.count("rest");
      res.status(status).json(body);
    };
    if (err instanceof HttpError) {
      answer(err.status, { error: err.message, ...err.body });
      return;
    }
    const e = err as { type?: string; status?: number; message?: string; expose?: boolean };
    if (e.type === "entity.parse.failed") {
      answer(400, { error: "the body is not valid JSON" });
      return;
    }
    if (e.type === "entity.too.large") {
      answer(413, { error: "the body is too large" });
      return;
    }
    // The body parser's other refusals (an unsupported charset or Content-Encoding, a body shorter than
    // its Content-Length) are http-errors marked `expose`: the client's fault, and safe to show.
    if (e.expose === true && typeof e.status === "number" && e.status >= 400 && e.status < 500) {
      answer(e.status, { error: `the body cannot be read: ${String(e.message).slice(0, 200)}` });
      return;
    }
    // Express's router: a path parameter that is not valid percent-encoding (`/api/users/%E0%A4%A`)
    if (err instanceof URIError) {
      answer(400, { error: "the URL is not valid percent-encoding" });
      return;
    }
    logger.error({ err: (err as Error).stack, path: req.path }, "request failed");
    res.status(500).json({ error: "internal error" });
  };
}

import { z } from "zod";

/**
 * The REST bodies the browser reads (console API). They are not in shared/ yet; when the server's schemas
 * land there, import those instead of these.
 */
export const SessionUserSchema = z.object({ name: z.string().min(1), role: z.string() });
export type SessionUser = z.infer<typeof SessionUserSchema>;

/** 200 from GET /api/session and POST /api/login */
export const SessionSchema = z.object({ user: SessionUserSchema, csrfToken: z.string().min(1) });
export type Session = z.infer<typeof SessionSchema>;

/** 202 / 409 from POST /api/robots/{id}/start|stop */
export const CommandOutcomeSchema = z.union([
  z.object({ accepted: z.literal(true) }),
  z.object({ accepted: z.literal(false), reason: z.string() }),
]);
export type CommandOutcome = z.infer<typeof CommandOutcomeSchema>;

/** Any error body: `{"error":"…"}` (some refusals say `reason`) */
export const ErrorBodySchema = z.object({ error: z.string().optional(), reason: z.string().optional() });

import { z } from "zod";
import { LogEntrySchema, ReasonSchema, RobotPresenceSchema } from "./messages.js";
import { RobotStateSchema } from "./state.js";

/** REST bodies of the console API (README "REST API"); the server validates, the client builds them. */
export const LoginBodySchema = z
  .object({
    username: z
      .string({ error: "must be a string" })
      .min(1, "must not be empty")
      .max(64, "must be at most 64 characters"),
    password: z
      .string({ error: "must be a string" })
      .min(1, "must not be empty")
      .max(256, "must be at most 256 characters"),
  })
  .strict();
export type LoginBody = z.infer<typeof LoginBodySchema>;

export const ThermometerBodySchema = z
  .object({
    value: z.number({ error: "must be a number" }).min(-60, "must be >= -60").max(100, "must be <= 100"),
  })
  .strict();
export type ThermometerBody = z.infer<typeof ThermometerBodySchema>;

export const ClockBodySchema = z
  .object({
    time: z
      .string({ error: "must be a string" })
      .regex(/^([01]\d|2[0-3]):[0-5]\d(:[0-5]\d)?$/, 'must be a time of day "HH:MM" or "HH:MM:SS"'),
  })
  .strict();
export type ClockBody = z.infer<typeof ClockBodySchema>;

export const ROLE_NAMES = ["admin", "operator"] as const;
export type RoleName = (typeof ROLE_NAMES)[number];

export interface PublicUser {
  name: string;
  role: RoleName;
}

export interface SessionInfo {
  user: PublicUser;
  csrfToken: string;
}

export interface StartReply {
  accepted: boolean;
  reason?: string;
}

/* ---- Schemas of the bodies the console answers with (the client validates with these) ---- */

export const PublicUserSchema: z.ZodType<PublicUser> = z
  .object({ name: z.string().min(1).max(64), role: z.enum(ROLE_NAMES) })
  .strict();

/** 200 from POST /api/login and GET /api/session */
export const SessionInfoSchema: z.ZodType<SessionInfo> = z
  .object({ user: PublicUserSchema, csrfToken: z.string().min(1) })
  .strict();

/** 202 / 409 from POST /api/robots/{id}/start|stop */
export const StartReplySchema: z.ZodType<StartReply> = z
  .object({ accepted: z.boolean(), reason: z.string().optional() })
  .strict();

/** Every error answer: `{"error":"value: must be a number"}`, sometimes with more fields (`accepted`). */
export const ErrorBodySchema = z.object({ error: z.string() }).loose();
export type ErrorBody = z.infer<typeof ErrorBodySchema>;

/** A console user's name: letters, digits, '.', '_' and '-', so it is safe in logs, topics and URLs. */
export const USER_NAME_RE = /^[A-Za-z0-9._-]{1,64}$/;
const userName = z
  .string({ error: "must be a string" })
  .regex(USER_NAME_RE, "must be 1-64 letters, digits, '.', '_' or '-'");
const newPassword = z
  .string({ error: "must be a string" })
  .min(8, "must be at least 8 characters")
  .max(256, "must be at most 256 characters");
const roleName = z.enum(ROLE_NAMES, { error: `must be one of ${ROLE_NAMES.join(", ")}` });

/** A user as the admin's user list shows it (never a hash). */
export const UserRecordSchema = z
  .object({ name: z.string(), role: z.enum(ROLE_NAMES), createdAt: z.number() })
  .strict();
export type UserRecord = z.infer<typeof UserRecordSchema>;

/** POST /api/users */
export const NewUserBodySchema = z.object({ name: userName, password: newPassword, role: roleName }).strict();
export type NewUserBody = z.infer<typeof NewUserBodySchema>;

/** PATCH /api/users/{name}: a new role, a new password, or both */
export const UserUpdateBodySchema = z
  .object({ role: roleName.optional(), password: newPassword.optional() })
  .strict()
  .refine((b) => b.role !== undefined || b.password !== undefined, "give a role, a password, or both");
export type UserUpdateBody = z.infer<typeof UserUpdateBodySchema>;

export const RUN_OUTCOMES = ["running", "done", "stopped", "interrupted"] as const;
export const RUN_SOURCES = ["robot", "import", "compare"] as const;
export type RunSource = (typeof RUN_SOURCES)[number];
export type RunOutcome = (typeof RUN_OUTCOMES)[number];

/**
 * One cleaning run, as the console recorded it from the robot's state stream: it begins when the phase
 * becomes `cleaning` and ends at `done` or `stopped` (`interrupted`: the console lost sight of it).
 * `startedAt`/`endedAt` are wall-clock ms (epoch); `durationMs` is the robot's own time from start to end.
 */
export const RunRecordSchema = z
  .object({
    id: z.number().int(),
    robot: z.string(),
    room: z.string(),
    user: z.string().nullable(),
    startedAt: z.number(),
    endedAt: z.number().nullable(),
    outcome: z.enum(RUN_OUTCOMES),
    reason: ReasonSchema.nullable(),
    message: z.string().nullable(),
    /** share of the known reachable tiles cleaned, 0..1 */
    coverage: z.number().min(0).max(1),
    durationMs: z.number().nullable(),
    moves: z.number().int(),
    bumps: z.number().int(),
    /** robot: a run of the robot; import: a run file an admin uploaded; compare: a simulated strategy comparison */
    source: z.enum(RUN_SOURCES),
    /** a recording of the run is kept (GET /api/history/{runId}/recording; docs/replay.md) */
    recorded: z.boolean(),
  })
  .strict();
export type RunRecord = z.infer<typeof RunRecordSchema>;

/** 200 from GET /api/history: newest first */
export const HistoryReplySchema = z.object({ runs: z.array(RunRecordSchema) }).strict();
export type HistoryReply = z.infer<typeof HistoryReplySchema>;

/** 200 from GET /api/robots/{id}/log: the robot's recent event log, oldest first */
export const LogReplySchema = z.object({ entries: z.array(LogEntrySchema) }).strict();
export type LogReply = z.infer<typeof LogReplySchema>;

/** One robot in 200 from GET /api/robots: its state, and which of its components are online (presence). */
export const RobotListEntrySchema = RobotStateSchema.extend({ presence: RobotPresenceSchema });
export type RobotListEntry = z.infer<typeof RobotListEntrySchema>;

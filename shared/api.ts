import { z } from "zod";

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

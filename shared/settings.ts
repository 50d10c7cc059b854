import { z } from "zod";

const hhmm = z.string().regex(/^([01]\d|2[0-3]):[0-5]\d$/, 'must be a time of day "HH:MM"');

/**
 * The settings an admin may change at run time (`PUT /api/settings`), published retained on
 * `ddr/{robot}/settings`; the cleaner applies them from its next START, the blinker at once.
 */
export const RuntimeSettingsSchema = z
  .object({
    maxTemperature: z
      .number({ error: "must be a number" })
      .min(-20, "must be >= -20")
      .max(60, "must be <= 60"),
    window: z.object({ from: hhmm, to: hhmm }).strict(),
    startDistance: z.number({ error: "must be a number" }).gt(0, "must be > 0").max(10, "must be <= 10"),
    sensorTimeoutMs: z
      .number()
      .int("must be a whole number")
      .min(500, "must be >= 500")
      .max(600_000, "must be <= 600000"),
    blinkMs: z
      .number()
      .int("must be a whole number")
      .min(100, "must be >= 100")
      .max(10_000, "must be <= 10000"),
    strategy: z.enum(["default", "seed"], { error: "must be default or seed" }),
    useMap: z.boolean({ error: "must be true or false" }),
  })
  .strict();
export type RuntimeSettings = z.infer<typeof RuntimeSettingsSchema>;

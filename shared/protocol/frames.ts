import { z } from "zod";
import { describeZodError, type Parsed } from "../validation.js";
import { COMMAND_TYPES } from "./commands.js";
import { HelloSchema } from "./hello.js";

const id = z.number().int().min(0);

/**
 * The server → client frames. The 2018 ones keep their exact shape (webpage-ready, sonar-activated,
 * collision with objectName); sonar-deactivated, move-done and error are new, and collision gained the
 * optional id and elapsedMs: old clients ignore both. A 2018 client is sent only the 2018 frames, in their
 * 2018 form (and error, to the client that caused it); `hello` answers a modern client's hello. Loose
 * objects on purpose, so the parser also reads the 2018 server (signed integer distances, sonar names like
 * "sonar-1") and fields added later.
 */
export const SimFrameSchema = z.discriminatedUnion("type", [
  HelloSchema,
  z.looseObject({ type: z.literal("webpage-ready"), arg: z.unknown().optional() }),
  z.looseObject({
    type: z.literal("sonar-activated"),
    arg: z.looseObject({ sonarName: z.string(), distance: z.number(), axis: z.enum(["x", "y"]) }),
  }),
  z.looseObject({ type: z.literal("sonar-deactivated"), arg: z.looseObject({ sonarName: z.string() }) }),
  z.looseObject({
    type: z.literal("collision"),
    arg: z.looseObject({
      objectName: z.string(),
      id: id.optional(),
      elapsedMs: z.number().min(0).optional(),
    }),
  }),
  z.looseObject({
    type: z.literal("move-done"),
    arg: z.looseObject({
      id: id.optional(),
      move: z.enum(COMMAND_TYPES),
      interrupted: z.enum(["halt", "replaced"]).optional(),
      elapsedMs: z.number().min(0).optional(),
    }),
  }),
  z.looseObject({ type: z.literal("error"), arg: z.looseObject({ reason: z.string(), id: id.optional() }) }),
]);
export type SimFrame = z.infer<typeof SimFrameSchema>;

/** Validate a decoded server frame (for robot adapters and test clients); never throws. */
export function parseSimEvent(value: unknown): Parsed<SimFrame> {
  const r = SimFrameSchema.safeParse(value);
  return r.success ? { ok: true, value: r.data } : { ok: false, error: describeZodError(r.error) };
}

import { z } from "zod";
import { describeZodError, type Parsed } from "../shared/validation.js";
import type { SimEvent } from "./simTypes.js";

/** The protocol name of each command kind, as move-done reports it. */
export const COMMAND_OF_KIND = {
  forward: "moveForward",
  backward: "moveBackward",
  turnLeft: "turnLeft",
  turnRight: "turnRight",
  halt: "alarm",
} as const;

const id = z.number().int().min(0);

/**
 * The server → client frames. The 2018 ones keep their exact shape (webpage-ready, sonar-activated,
 * collision with objectName); sonar-deactivated, move-done and error are new, and collision gained the
 * optional id and elapsedMs: old clients ignore both. Loose objects on purpose, so the parser also reads
 * the 2018 server (signed integer distances, sonar names like "sonar-1") and fields added later.
 */
export const SimFrameSchema = z.discriminatedUnion("type", [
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
      move: z.enum(["moveForward", "moveBackward", "turnLeft", "turnRight", "alarm"]),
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

/** The frame a World event goes out as. Pure, so adapters and tests can share the mapping. */
export function eventToFrame(e: SimEvent): SimFrame {
  const idPart = e.type !== "sonar" && e.id !== undefined ? { id: e.id } : {};
  switch (e.type) {
    case "sonar":
      return e.distance === null
        ? { type: "sonar-deactivated", arg: { sonarName: e.name } }
        : { type: "sonar-activated", arg: { sonarName: e.name, distance: e.distance, axis: e.axis } };
    case "collision":
      return { type: "collision", arg: { objectName: e.objectName, ...idPart, elapsedMs: e.elapsedMs } };
    case "moveDone": {
      const cut = e.interrupted ? { interrupted: e.interrupted, elapsedMs: e.elapsedMs } : {};
      return { type: "move-done", arg: { ...idPart, move: COMMAND_OF_KIND[e.kind], ...cut } };
    }
    case "ignored":
      return { type: "error", arg: { reason: `${COMMAND_OF_KIND[e.kind]} ignored: ${e.reason}`, ...idPart } };
  }
}

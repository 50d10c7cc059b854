import { z } from "zod";
import type { Move } from "../messages.js";
import { TURN_MS } from "../robot.js";
import { describeZodError, type Parsed } from "../validation.js";
import { encodeFrame } from "./FrameCodec.js";
import type { Dialect } from "./hello.js";

/**
 * The client → server commands of the 2018 virtual-robot protocol (spec/virtual-robot-2018.md §1.3), as zod
 * schemas: the contract between the sim (which reads them) and the robot adapter (which writes them). Unknown
 * extra keys are tolerated (2018 clients send some); `arg` is in ms; an optional integer `id` is echoed by
 * the events that end the motion. The two dialects differ in one rule: a move needs its `arg` in the modern
 * one (a forgotten duration must not send the robot off until it hits something), while a 2018 client's
 * move without `arg` runs until a collision, as 2018's `undefined >= 0` made it.
 */
export const COMMAND_TYPES = ["moveForward", "moveBackward", "turnLeft", "turnRight", "alarm"] as const;
export type CommandType = (typeof COMMAND_TYPES)[number];
export type MoveCommandType = Exclude<CommandType, "alarm">;

/** Longest accepted duration: ten minutes of sim time is far beyond any room. */
export const MAX_ARG_MS = 600_000;

const needNumber = (what: string) => ({
  error: (iss: { input: unknown }) =>
    iss.input === undefined ? "is required" : `must be a number (${what})`,
});
const id = z
  .number(needNumber("an integer id"))
  .int("must be an integer")
  .min(0, "must be >= 0")
  .max(Number.MAX_SAFE_INTEGER, "must be a safe integer");
const moveArg = z
  .number(needNumber("ms, < 0 for until a collision"))
  .max(MAX_ARG_MS, `must be <= ${MAX_ARG_MS}`);
const turnArg = z.number(needNumber("ms")).min(0, "must be >= 0").max(MAX_ARG_MS, `must be <= ${MAX_ARG_MS}`);

/** A 2018 move without `arg`: until a collision or an alarm. */
export const UNTIL_COLLISION_MS = -1;

const move = <T extends string>(type: T) =>
  z.object({ type: z.literal(type), arg: moveArg, id: id.optional() });
const move2018 = <T extends string>(type: T) =>
  z.object({ type: z.literal(type), arg: moveArg.default(UNTIL_COLLISION_MS), id: id.optional() });
const turn = <T extends string>(type: T) =>
  z.object({ type: z.literal(type), arg: turnArg.default(TURN_MS), id: id.optional() });

export const CommandSchemas = {
  moveForward: move("moveForward"),
  moveBackward: move("moveBackward"),
  turnLeft: turn("turnLeft"),
  turnRight: turn("turnRight"),
  /** stop; any `arg` (the course sends 0 or 1000) is ignored */
  alarm: z.object({ type: z.literal("alarm"), arg: z.unknown().optional(), id: id.optional() }),
} as const;

const CommandSchemas2018 = {
  ...CommandSchemas,
  moveForward: move2018("moveForward"),
  moveBackward: move2018("moveBackward"),
} as const;

/** A command as a client writes it. */
export type ProtocolCommand =
  | { type: "moveForward" | "moveBackward"; arg: number; id?: number }
  | { type: "turnLeft" | "turnRight"; arg?: number; id?: number }
  | { type: "alarm"; id?: number };

/** A command as the server reads it: validated, a turn's default duration filled in. */
export type ValidCommand = z.output<(typeof CommandSchemas)[CommandType]>;

/**
 * Validate one decoded frame as a command, or say what is wrong:
 * `unknown type "fly" (expected …)`, `moveForward: arg: must be a number (…)`.
 */
export function parseProtocolCommand(value: unknown, dialect: Dialect = "modern"): Parsed<ValidCommand> {
  if (typeof value !== "object" || value === null || Array.isArray(value)) {
    return { ok: false, error: 'a command must be a JSON object like {"type":"moveForward","arg":300}' };
  }
  const type = (value as { type?: unknown }).type;
  const expected = `expected ${COMMAND_TYPES.slice(0, -1).join(", ")} or alarm`;
  if (typeof type !== "string") {
    return {
      ok: false,
      error: `type: ${type === undefined ? "is required" : "must be a string"} (${expected})`,
    };
  }
  if (!(COMMAND_TYPES as readonly string[]).includes(type)) {
    return { ok: false, error: `unknown type ${JSON.stringify(type.slice(0, 40))} (${expected})` };
  }
  const schemas = dialect === "2018" ? CommandSchemas2018 : CommandSchemas;
  const parsed = schemas[type as CommandType].safeParse(value);
  if (!parsed.success) return { ok: false, error: `${type}: ${describeZodError(parsed.error)}` };
  return { ok: true, value: parsed.data };
}

/** One command frame, ready to write to the socket: `;{"type":"moveForward","arg":300,"id":4};\n`. */
export function encodeCommand(cmd: ProtocolCommand): string {
  return encodeFrame(cmd);
}

const MOVE_COMMAND = { w: "moveForward", s: "moveBackward", a: "turnLeft", d: "turnRight" } as const;

/** The protocol command for a `ddr/{robot}/move` message (w s a d h), its `seq` as the id. */
export function moveToCommand(m: Move): ProtocolCommand {
  if (m.move === "h") return { type: "alarm", id: m.seq };
  return { type: MOVE_COMMAND[m.move], arg: m.ms, id: m.seq };
}

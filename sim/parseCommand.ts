import { parseProtocolCommand } from "../shared/protocol/commands.js";
import type { Dialect } from "../shared/protocol/hello.js";
import type { Parsed } from "../shared/validation.js";
import type { WorldCommand } from "./simTypes.js";

const KIND_OF_COMMAND = {
  moveForward: "forward",
  moveBackward: "backward",
  turnLeft: "turnLeft",
  turnRight: "turnRight",
} as const;

/**
 * Validate one decoded frame (shared/protocol's schemas) and translate it to a World command, or say what is
 * wrong. The wire knows nothing of the World: this is the sim's side of the contract. A 2018 client's
 * motions are `concurrent`: 2018 let the robot turn while it moved.
 */
export function parseCommand(value: unknown, dialect: Dialect = "modern"): Parsed<WorldCommand> {
  const parsed = parseProtocolCommand(value, dialect);
  if (!parsed.ok) return parsed;
  const cmd = parsed.value;
  const idPart = cmd.id === undefined ? {} : { id: cmd.id };
  if (cmd.type === "alarm") return { ok: true, value: { kind: "halt", ...idPart } };
  const concurrent = dialect === "2018" ? { concurrent: true } : {};
  return { ok: true, value: { kind: KIND_OF_COMMAND[cmd.type], ms: cmd.arg, ...idPart, ...concurrent } };
}

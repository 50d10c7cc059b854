import type { SimFrame } from "../shared/protocol/frames.js";
import type { SimEvent } from "./simTypes.js";

/** The protocol name of each command kind, as move-done reports it. */
export const COMMAND_OF_KIND = {
  forward: "moveForward",
  backward: "moveBackward",
  turnLeft: "turnLeft",
  turnRight: "turnRight",
  halt: "alarm",
} as const;

/** The frame a World event goes out as. Pure, so the server and tests share the mapping. */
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

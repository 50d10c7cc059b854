import { randomUUID } from "node:crypto";
import { z } from "zod";
import type { PublicUser } from "../../shared/api.js";
import type { RoomCmd } from "../../shared/messages.js";
import { RobotStateSchema, type RobotState } from "../../shared/state.js";
import { ROBOT_ID_RE, topics } from "../../shared/topics.js";
import type { MqttBus } from "../mqtt/MqttBus.js";
import type { ApiRegistry } from "./ApiRegistry.js";
import { HttpError } from "./errors.js";
import type { RobotDirectory } from "./RobotDirectory.js";
import { robotId } from "./robotRoutes.js";

export interface RoomRoutesDeps {
  bus: Pick<MqttBus, "publish">;
  directory: RobotDirectory;
  replyTimeoutMs: number;
  /** a physical robot has no simulated room: nobody can carry it back from the console */
  robotKind: "virtual" | "physical";
}

const ErrorSchema = z.object({ error: z.string() });
const idParam = { id: { description: "the robot's id (default ddr)", pattern: ROBOT_ID_RE.source } };

/**
 * Ask the robot's cleaner (which asks its sim) to carry the robot back or load a room; answers the robot's
 * state once the cleaner has taken it in. Refused (409) while a run is going on: the cleaner checks it, in
 * its event queue, so a START cannot slip in between.
 */
export async function placeRobot(
  deps: RoomRoutesDeps,
  id: string,
  cmd: Omit<RoomCmd, "id">,
): Promise<RobotState> {
  if (deps.robotKind === "physical")
    throw new HttpError(409, "a physical robot has no simulated room: carry it to the start point yourself");
  if (!deps.directory.get(id)) throw new HttpError(404, `no robot ${id} has reported yet`);
  const message = { ...cmd, id: randomUUID() } as RoomCmd;
  const reply = deps.directory.awaitReply(message.id, deps.replyTimeoutMs);
  await deps.bus.publish(topics.roomCmd(id), message);
  const answer = await reply;
  if (!answer) throw new HttpError(504, `the cleaner of ${id} did not answer`);
  if (!answer.ok) throw new HttpError(409, answer.reason ?? "refused");
  const state = deps.directory.get(id);
  if (!state) throw new HttpError(504, `no state from the cleaner of ${id}`);
  return state;
}

/**
 * POST /api/robots/{id}/room/reset: "carry back", the person lifting the simulated robot onto its start
 * pose (not a robot command: START and STOP stay the only ones).
 */
export function roomRoutes(api: ApiRegistry, deps: RoomRoutesDeps): void {
  api.route(
    {
      method: "post",
      path: "/robots/:id/room/reset",
      tag: "rooms",
      summary:
        "Carry the simulated robot back onto its start pose: halted, the room's moving and timed obstacles start over",
      description:
        "Any logged-in user, only while the robot is not cleaning. The cleaner then knows the robot is on the start pose (phase idle); the last run stays in the history.",
      access: "user",
      params: idParam,
      responses: {
        200: {
          description: "the robot's new state: on the start pose, phase idle",
          schema: RobotStateSchema,
        },
        404: { description: "no such robot has reported yet", schema: ErrorSchema },
        409: { description: "the robot is cleaning, or it is a physical robot", schema: ErrorSchema },
        504: { description: "the cleaner or the sim did not answer", schema: ErrorSchema },
      },
    },
    async (req, res) => {
      const id = robotId(req.params.id);
      const user = req.user as PublicUser;
      res.json(await placeRobot(deps, id, { action: "carryBack", user: user.name }));
    },
  );
}

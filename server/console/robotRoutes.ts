import { randomUUID } from "node:crypto";
import { Router } from "express";
import type { PublicUser, StartReply } from "../../shared/api.js";
import type { Cmd } from "../../shared/messages.js";
import { ROBOT_ID_RE, topics } from "../../shared/topics.js";
import type { MqttBus } from "../mqtt/MqttBus.js";
import { HttpError } from "./errors.js";
import type { RobotDirectory } from "./RobotDirectory.js";

export interface RobotRoutesDeps {
  bus: MqttBus;
  directory: RobotDirectory;
  replyTimeoutMs: number;
}

function robotId(raw: string | string[] | undefined): string {
  const id = typeof raw === "string" ? raw : "";
  if (!ROBOT_ID_RE.test(id)) throw new HttpError(400, `robot id must match ${ROBOT_ID_RE.source}`);
  return id;
}

/**
 * GET /api/robots, GET /api/robots/:id, POST /api/robots/:id/start|stop. START and STOP are the only commands
 * a person can give: there is no route that moves the robot.
 */
export function robotRoutes(deps: RobotRoutesDeps): Router {
  const router = Router();

  router.get("/", (_req, res) => {
    res.json(deps.directory.list());
  });

  router.get("/:id", (req, res) => {
    const id = robotId(req.params.id);
    const state = deps.directory.get(id);
    if (!state) throw new HttpError(404, `no robot ${id} has reported yet`);
    res.json(state);
  });

  for (const cmd of ["start", "stop"] as const) {
    router.post(`/:id/${cmd}`, async (req, res) => {
      const id = robotId(req.params.id);
      const user = req.user as PublicUser;
      const message: Cmd = { cmd, id: randomUUID(), user: user.name };
      const reply = deps.directory.awaitReply(message.id, deps.replyTimeoutMs);
      await deps.bus.publish(topics.cmd(id), message);
      const answer = await reply;
      if (!answer) throw new HttpError(504, `the cleaner of ${id} did not answer`, { accepted: false });
      const body: StartReply = answer.ok
        ? { accepted: true }
        : { accepted: false, reason: answer.reason ?? "refused" };
      res.status(answer.ok ? 202 : 409).json(body);
    });
  }

  return router;
}

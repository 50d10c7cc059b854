import { z } from "zod";
import {
  LogReplySchema,
  RobotListEntrySchema,
  StartReplySchema,
  type PublicUser,
  type RobotListEntry,
  type StartReply,
} from "../../shared/api.js";
import type { CmdReply } from "../../shared/messages.js";
import type { Clock } from "../../shared/clock.js";
import { RobotStateSchema } from "../../shared/state.js";
import { ROBOT_ID_RE, topics } from "../../shared/topics.js";
import { BrokerUnreachableError, type MqttBus } from "../mqtt/MqttBus.js";
import type { ApiRegistry } from "./ApiRegistry.js";
import { HttpError } from "./errors.js";
import type { RobotDirectory } from "./RobotDirectory.js";
import { sendCommand } from "./sendCommand.js";

export interface RobotRoutesDeps {
  bus: Pick<MqttBus, "publish">;
  directory: RobotDirectory;
  /** stamps the commands and times the wait for their answers */
  wallClock: Clock;
  replyTimeoutMs: number;
}

/** The robot id of a route, checked before it goes into a topic. */
export function robotId(raw: unknown): string {
  const id = typeof raw === "string" ? raw : "";
  if (!ROBOT_ID_RE.test(id)) throw new HttpError(400, `robot id must match ${ROBOT_ID_RE.source}`);
  return id;
}

const idParam = { id: { description: "the robot's id (default ddr)", pattern: ROBOT_ID_RE.source } };

/**
 * GET /api/robots, GET /api/robots/{id}, its log, POST /api/robots/{id}/start|stop. START and STOP are the
 * only commands a person can give: there is no route that moves the robot.
 */
export function robotRoutes(api: ApiRegistry, deps: RobotRoutesDeps): void {
  api.route(
    {
      method: "get",
      path: "/robots",
      tag: "robots",
      summary: "Every robot that has reported, with its whole state and which of its components are online",
      access: "user",
      responses: {
        200: { description: "the robots' states and presence", schema: z.array(RobotListEntrySchema) },
      },
    },
    (_req, res) => {
      const robots: RobotListEntry[] = deps.directory
        .list()
        .map((state) => ({ ...state, presence: deps.directory.presenceOf(state.robot) }));
      res.json(robots);
    },
  );

  api.route(
    {
      method: "get",
      path: "/robots/:id",
      tag: "robots",
      summary: "One robot's state: phase, reason, message, pose, map, progress, conditions, lamp, …",
      access: "user",
      params: idParam,
      responses: {
        200: { description: "the state", schema: RobotStateSchema },
        404: { description: "no such robot has reported yet", schema: z.object({ error: z.string() }) },
      },
    },
    (req, res) => {
      const id = robotId(req.params.id);
      const state = deps.directory.get(id);
      if (!state) throw new HttpError(404, `no robot ${id} has reported yet`);
      res.json(state);
    },
  );

  api.route(
    {
      method: "get",
      path: "/robots/:id/log",
      tag: "robots",
      summary: "The robot's recent event log (the live one is on MQTT ddr/{robot}/log)",
      access: "user",
      params: idParam,
      responses: { 200: { description: "up to 200 lines, oldest first", schema: LogReplySchema } },
    },
    (req, res) => {
      res.json({ entries: deps.directory.log(robotId(req.params.id)) });
    },
  );

  for (const cmd of ["start", "stop"] as const) {
    api.route(
      {
        method: "post",
        path: `/robots/:id/${cmd}`,
        tag: "robots",
        summary:
          cmd === "start"
            ? "START cleaning: accepted only if the robot is at the start-point and the conditions hold"
            : "STOP cleaning",
        access: "user",
        params: idParam,
        responses: {
          202: { description: "accepted", schema: StartReplySchema },
          409: { description: "refused, with a sentence saying why", schema: StartReplySchema },
          503: {
            description: "the MQTT broker is unreachable: nothing was sent",
            schema: z.object({ error: z.string() }),
          },
          504: {
            description:
              "the cleaner did not answer in time: the command was withdrawn, and a cleaner that gets it later refuses it",
            schema: z.object({ error: z.string() }),
          },
        },
      },
      async (req, res) => {
        const id = robotId(req.params.id);
        const user = req.user as PublicUser;
        let answer: CmdReply | null;
        try {
          answer = await sendCommand(deps, topics.cmd(id), { cmd, user: user.name }, deps.replyTimeoutMs);
        } catch (err) {
          if (!(err instanceof BrokerUnreachableError)) throw err;
          throw new HttpError(503, `the MQTT broker is unreachable: ${cmd.toUpperCase()} was not sent`, {
            accepted: false,
          });
        }
        if (!answer) throw new HttpError(504, `the cleaner of ${id} did not answer`, { accepted: false });
        const body: StartReply = answer.ok
          ? { accepted: true }
          : { accepted: false, reason: answer.reason ?? "refused" };
        res.status(answer.ok ? 202 : 409).json(body);
      },
    );
  }
}

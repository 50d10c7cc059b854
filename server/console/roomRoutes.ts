import { readFile, rm } from "node:fs/promises";
import path from "node:path";
import { z } from "zod";
import type { PublicUser } from "../../shared/api.js";
import type { Clock } from "../../shared/clock.js";
import type { CmdReply } from "../../shared/messages.js";
import { SavedMapSchema, type SavedMap } from "../../shared/savedMap.js";
import { ROOM_ID_RE } from "../../shared/scene.js";
import { RobotStateSchema, type RobotState } from "../../shared/state.js";
import { ROBOT_ID_RE, topics } from "../../shared/topics.js";
import { describeZodError } from "../../shared/validation.js";
import { BrokerUnreachableError, type MqttBus } from "../mqtt/MqttBus.js";
import { RoomError, type RoomLibrary } from "../rooms/RoomLibrary.js";
import type { ApiRegistry } from "./ApiRegistry.js";
import { HttpError, parseBody } from "./errors.js";
import type { RobotDirectory } from "./RobotDirectory.js";
import { robotId } from "./robotRoutes.js";
import { sendCommand } from "./sendCommand.js";

export interface RoomRoutesDeps {
  bus: Pick<MqttBus, "publish">;
  directory: RobotDirectory;
  /** stamps the room commands and times the wait for their answers */
  wallClock: Clock;
  replyTimeoutMs: number;
  /** a physical robot has no simulated room: nobody can carry it back from the console */
  robotKind: "virtual" | "physical";
  library: RoomLibrary;
  /** MAPS_DIR: the saved maps, `{room}.json` */
  mapsDir: string;
}

const roomParam = { id: { description: "the room's id (its scene name)", pattern: ROOM_ID_RE.source } };
const RoomEntrySchema = z.object({
  id: z.string(),
  name: z.string(),
  cols: z.number().int(),
  rows: z.number().int(),
  builtIn: z.boolean(),
});
const SceneBodySchema = z.object({ name: z.string() }).loose();
const LegacyBodySchema = z
  .object({
    legacy: z.string({ error: "must be the text of a 2018 sceneConfig.js" }).max(512 * 1024),
    name: z.string().regex(ROOM_ID_RE, "must be 1-40 lowercase letters, digits or '-'"),
    startDistance: z
      .number({ error: "must be a number" })
      .gt(0, "must be > 0")
      .max(10, "must be <= 10")
      .default(1),
  })
  .strict();
const SwitchBodySchema = z.object({ room: z.string().regex(ROOM_ID_RE, "must be a room id") }).strict();

function roomId(raw: unknown): string {
  const id = typeof raw === "string" ? raw : "";
  if (!ROOM_ID_RE.test(id)) throw new HttpError(400, `room id must match ${ROOM_ID_RE.source}`);
  return id;
}

/** Library errors as HTTP answers (400 names the field, 404, 409). */
async function answering<T>(work: () => Promise<T>): Promise<T> {
  try {
    return await work();
  } catch (err) {
    if (err instanceof RoomError) throw new HttpError(err.status, err.message);
    throw err;
  }
}

const ErrorSchema = z.object({ error: z.string() });

/** MAPS_DIR/{room}.json as the cleaner would read it; 404 when there is none or it is not a map of the room. */
async function savedMapOf(mapsDir: string, room: string): Promise<SavedMap> {
  let text: string;
  try {
    text = await readFile(path.join(mapsDir, `${room}.json`), "utf8");
  } catch (err) {
    if ((err as NodeJS.ErrnoException).code === "ENOENT")
      throw new HttpError(404, `room ${room} has no saved map yet`);
    throw err;
  }
  const unusable = (why: string) => new HttpError(404, `the saved map of ${room} is not usable: ${why}`);
  let data: unknown;
  try {
    data = JSON.parse(text);
  } catch {
    throw unusable("not valid JSON");
  }
  const parsed = SavedMapSchema.safeParse(data);
  if (!parsed.success) throw unusable(describeZodError(parsed.error));
  if (parsed.data.room !== room) throw unusable(`it is the map of ${parsed.data.room}`);
  return parsed.data;
}
const idParam = { id: { description: "the robot's id (default ddr)", pattern: ROBOT_ID_RE.source } };

/**
 * Ask the robot's cleaner (which asks its sim) to carry the robot back or load a room; answers the robot's
 * state once the cleaner has taken it in. Refused (409) while a run is going on: the cleaner checks it, in
 * its event queue, so a START cannot slip in between.
 */
export async function placeRobot(
  deps: RoomRoutesDeps,
  id: string,
  cmd: { action: "carryBack"; user: string } | { action: "load"; user: string; scene: unknown },
): Promise<RobotState> {
  if (deps.robotKind === "physical")
    throw new HttpError(409, "a physical robot has no simulated room: carry it to the start point yourself");
  if (!deps.directory.get(id)) throw new HttpError(404, `no robot ${id} has reported yet`);
  let answer: CmdReply | null;
  try {
    answer = await sendCommand(deps, topics.roomCmd(id), cmd, deps.replyTimeoutMs);
  } catch (err) {
    if (!(err instanceof BrokerUnreachableError)) throw err;
    throw new HttpError(503, "the MQTT broker is unreachable: nothing was sent");
  }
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
        503: { description: "the MQTT broker is unreachable: nothing was sent", schema: ErrorSchema },
        504: { description: "the cleaner or the sim did not answer", schema: ErrorSchema },
      },
    },
    async (req, res) => {
      const id = robotId(req.params.id);
      const user = req.user as PublicUser;
      res.json(await placeRobot(deps, id, { action: "carryBack", user: user.name }));
    },
  );
  libraryRoutes(api, deps, deps.library);
}

/**
 * The room library (GET/POST/PUT/DELETE /api/rooms), a robot's room (PUT /api/robots/{id}/room) and the
 * saved maps (DELETE /api/maps/{room}). Reading is for every user; every write is the admins'.
 */
function libraryRoutes(api: ApiRegistry, deps: RoomRoutesDeps, library: RoomLibrary): void {
  const inUse = (id: string) => deps.directory.list().some((s) => s.room === id);
  api.route(
    {
      method: "get",
      path: "/rooms",
      tag: "rooms",
      summary: "Every room: the built-in ones and those admins saved",
      access: "user",
      responses: { 200: { description: "the rooms", schema: z.array(RoomEntrySchema) } },
    },
    (_req, res) => {
      res.json(library.list());
    },
  );
  api.route(
    {
      method: "get",
      path: "/rooms/:id",
      tag: "rooms",
      summary: "One room as a scene (ARCHITECTURE §5): its export",
      access: "user",
      params: roomParam,
      responses: {
        200: { description: "the scene", schema: SceneBodySchema },
        404: { description: "no such room", schema: ErrorSchema },
      },
    },
    (req, res) => {
      const id = roomId(req.params.id);
      const scene = library.get(id);
      if (!scene) throw new HttpError(404, `no room ${id}`);
      res.json(scene);
    },
  );
  api.route(
    {
      method: "post",
      path: "/rooms",
      tag: "rooms",
      summary: "A new room: a scene, or a 2018 sceneConfig.js to convert ({legacy, name, startDistance})",
      access: "admin",
      body: z.union([LegacyBodySchema, SceneBodySchema]),
      responses: {
        201: { description: "saved", schema: z.object({ id: z.string() }) },
        400: { description: "not a room: the field and why", schema: ErrorSchema },
        409: { description: "a room of that name exists", schema: ErrorSchema },
      },
    },
    async (req, res) => {
      const body = req.body as unknown;
      const isLegacy = typeof body === "object" && body !== null && "legacy" in body;
      const scene = await answering(() => {
        if (!isLegacy) return library.create(body);
        const legacy = parseBody(LegacyBodySchema, body);
        return library.importLegacy(legacy.legacy, legacy.name, legacy.startDistance);
      });
      res.status(201).json({ id: scene.name });
    },
  );
  api.route(
    {
      method: "put",
      path: "/rooms/:id",
      tag: "rooms",
      summary: "Save over a room (not a built-in one); a new name renames it",
      access: "admin",
      params: roomParam,
      body: SceneBodySchema,
      responses: {
        200: { description: "saved", schema: z.object({ id: z.string() }) },
        400: { description: "not a room: the field and why", schema: ErrorSchema },
        404: { description: "no such room", schema: ErrorSchema },
        409: { description: "a built-in room, or a rename of a room in use", schema: ErrorSchema },
      },
    },
    async (req, res) => {
      const id = roomId(req.params.id);
      const scene = await answering(() => library.update(id, req.body, inUse));
      res.json({ id: scene.name });
    },
  );
  api.route(
    {
      method: "delete",
      path: "/rooms/:id",
      tag: "rooms",
      summary: "Delete a room (not a built-in one, not one a robot runs)",
      access: "admin",
      params: roomParam,
      responses: {
        204: { description: "deleted" },
        404: { description: "no such room", schema: ErrorSchema },
        409: { description: "a built-in room, or in use", schema: ErrorSchema },
      },
    },
    async (req, res) => {
      const id = roomId(req.params.id);
      await answering(() => library.delete(id, inUse));
      res.status(204).end();
    },
  );
  api.route(
    {
      method: "put",
      path: "/robots/:id/room",
      tag: "rooms",
      summary:
        "Switch the robot to another room, at once (sim, the cleaner's room, start and end): not while it cleans",
      access: "admin",
      params: idParam,
      body: SwitchBodySchema,
      responses: {
        200: { description: "the robot's new state, in the new room", schema: RobotStateSchema },
        404: { description: "no such room or robot", schema: ErrorSchema },
        409: { description: "the robot is cleaning, or it is a physical robot", schema: ErrorSchema },
        503: { description: "the MQTT broker is unreachable: nothing was sent", schema: ErrorSchema },
        504: { description: "the cleaner or the sim did not answer", schema: ErrorSchema },
      },
    },
    async (req, res) => {
      const id = robotId(req.params.id);
      const { room } = parseBody(SwitchBodySchema, req.body);
      const scene = library.get(room);
      if (!scene) throw new HttpError(404, `no room ${room}`);
      const user = req.user as PublicUser;
      const state = await placeRobot(deps, id, { action: "load", user: user.name, scene });
      await library.setRoomOf(id, room);
      res.json(state);
    },
  );
  api.route(
    {
      method: "get",
      path: "/maps/:id",
      tag: "rooms",
      summary: "A room's saved map (what its next START begins from): obstacles x, the rest 0",
      description:
        "The dashboard draws it before the first START. A file the cleaner would not use (not a map of this room) is answered 404 with why.",
      access: "user",
      params: roomParam,
      responses: {
        200: { description: "the saved map (ARCHITECTURE §5)", schema: SavedMapSchema },
        404: { description: "no usable saved map for this room", schema: ErrorSchema },
      },
    },
    async (req, res) => {
      const id = roomId(req.params.id);
      res.json(await savedMapOf(deps.mapsDir, id));
    },
  );
  api.route(
    {
      method: "delete",
      path: "/maps/:id",
      tag: "rooms",
      summary: "Forget a room's saved map: its next run starts from an empty map",
      access: "admin",
      params: roomParam,
      responses: { 204: { description: "forgotten (or there was none)" } },
    },
    async (req, res) => {
      const id = roomId(req.params.id);
      await rm(path.join(deps.mapsDir, `${id}.json`), { force: true });
      res.status(204).end();
    },
  );
}

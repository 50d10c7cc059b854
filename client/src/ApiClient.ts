import { z } from "zod";
import {
  ErrorBodySchema,
  HistoryReplySchema,
  LogReplySchema,
  RobotListEntrySchema,
  SessionInfoSchema,
  StartReplySchema,
  UserRecordSchema,
  type ClockBody,
  type HistoryReply,
  type LoginBody,
  type LogReply,
  type NewUserBody,
  type RobotListEntry,
  type SessionInfo,
  type StartReply,
  type ThermometerBody,
  type UserRecord,
  type UserUpdateBody,
} from "../../shared/api.js";
import { RunFileSchema, type RunFile } from "../../shared/runFile.js";
import { SavedMapSchema, type SavedMap } from "../../shared/savedMap.js";
import { parseScene, type Scene } from "../../shared/scene.js";
import { RuntimeSettingsSchema, type RuntimeSettings } from "../../shared/settings.js";
import { RobotStateSchema, type RobotState } from "../../shared/state.js";
import { DEFAULT_ROBOT_ID } from "../../shared/topics.js";
import { parseWith } from "../../shared/validation.js";

/** What a call to the console API gave: a validated body, or an error a person can read. */
export type ApiResult<T> =
  | { ok: true; status: number; value: T }
  | { ok: false; status: number; error: string; retryAfterS: number | null };

const RobotListSchema = z.array(RobotListEntrySchema);
const UserListSchema = z.array(UserRecordSchema);
/** GET /api/rooms: one entry a room of the library */
const RoomListSchema = z.array(
  z.object({ id: z.string(), name: z.string(), cols: z.number(), rows: z.number(), builtIn: z.boolean() }),
);
export type RoomListEntry = z.infer<typeof RoomListSchema>[number];
const RoomIdSchema = z.object({ id: z.string() });
const RunIdSchema = z.object({ runId: z.number().int() });
const RunIdsSchema = z.object({ runIds: z.array(z.number().int()) });

/**
 * The browser's client of the console REST API (shared/api.ts). It keeps the session's CSRF token and sends
 * it on every state-changing request; it never throws: network failures and bad bodies come back as
 * `ok: false`.
 */
export class ApiClient {
  private csrfToken: string | null = null;

  constructor(
    private robotId: string = DEFAULT_ROBOT_ID,
    private readonly fetchFn: typeof fetch = (input, init) => fetch(input, init),
  ) {}

  get robot(): string {
    return this.robotId;
  }

  /** The robot START, STOP and the state mean from now on (the dashboard's robot selector). */
  setRobot(id: string): void {
    this.robotId = id;
  }

  async session(): Promise<ApiResult<SessionInfo>> {
    return this.remember(await this.call("GET", "/api/session", undefined, SessionInfoSchema, [200]));
  }

  async login(username: string, password: string): Promise<ApiResult<SessionInfo>> {
    const body: LoginBody = { username, password };
    return this.remember(await this.call("POST", "/api/login", body, SessionInfoSchema, [200]));
  }

  async logout(): Promise<ApiResult<unknown>> {
    const result = await this.call("POST", "/api/logout", undefined, null, [200, 204]);
    this.csrfToken = null;
    return result;
  }

  /** START or STOP: 202 accepted, 409 refused with a sentence saying why. */
  async command(cmd: "start" | "stop"): Promise<ApiResult<StartReply>> {
    return this.call("POST", `${this.robotPath()}/${cmd}`, undefined, StartReplySchema, [202, 409]);
  }

  /** every robot that has reported: its state and which of its components are online */
  async robots(): Promise<ApiResult<RobotListEntry[]>> {
    return this.call("GET", "/api/robots", undefined, RobotListSchema, [200]);
  }

  async robotState(): Promise<ApiResult<RobotState>> {
    return this.call("GET", this.robotPath(), undefined, RobotStateSchema, [200]);
  }

  async robotLog(): Promise<ApiResult<LogReply>> {
    return this.call("GET", `${this.robotPath()}/log`, undefined, LogReplySchema, [200]);
  }

  /** "carry back": the simulated robot onto its start pose (not while cleaning); the robot's new state */
  async carryBack(): Promise<ApiResult<RobotState>> {
    return this.call("POST", `${this.robotPath()}/room/reset`, undefined, RobotStateSchema, [200]);
  }

  /** the room's saved map (what its next START begins from); 404 when it has none */
  async savedMap(room: string): Promise<ApiResult<SavedMap>> {
    const path = `/api/maps/${encodeURIComponent(room)}`;
    return this.call("GET", path, undefined, SavedMapSchema, [200]);
  }

  async history(limit = 50): Promise<ApiResult<HistoryReply>> {
    const query = `?robot=${encodeURIComponent(this.robotId)}&limit=${limit}`;
    return this.call("GET", `/api/history${query}`, undefined, HistoryReplySchema, [200]);
  }

  /** a run's recording, the run file (docs/replay.md), to replay */
  async recording(runId: number): Promise<ApiResult<RunFile>> {
    return this.call("GET", `/api/history/${runId}/recording`, undefined, RunFileSchema, [200]);
  }

  /** import a run file (admin): it becomes a run of the history */
  async importRecording(file: unknown): Promise<ApiResult<{ runId: number }>> {
    return this.call("POST", "/api/recordings", file, RunIdSchema, [201]);
  }

  /** run each strategy on the room in a simulation of its own (never the live robot) */
  async compare(room: string, strategies: string[]): Promise<ApiResult<{ runIds: number[] }>> {
    const path = `/api/rooms/${encodeURIComponent(room)}/compare`;
    return this.call("POST", path, { strategies }, RunIdsSchema, [202]);
  }

  async settings(): Promise<ApiResult<RuntimeSettings>> {
    return this.call("GET", this.settingsPath(), undefined, RuntimeSettingsSchema, [200]);
  }

  async saveSettings(body: RuntimeSettings): Promise<ApiResult<RuntimeSettings>> {
    return this.call("PUT", this.settingsPath(), body, RuntimeSettingsSchema, [200]);
  }

  async users(): Promise<ApiResult<UserRecord[]>> {
    return this.call("GET", "/api/users", undefined, UserListSchema, [200]);
  }

  async addUser(body: NewUserBody): Promise<ApiResult<UserRecord>> {
    return this.call("POST", "/api/users", body, UserRecordSchema, [201]);
  }

  async updateUser(name: string, body: UserUpdateBody): Promise<ApiResult<UserRecord>> {
    return this.call("PATCH", `/api/users/${encodeURIComponent(name)}`, body, UserRecordSchema, [200]);
  }

  async removeUser(name: string): Promise<ApiResult<unknown>> {
    return this.call("DELETE", `/api/users/${encodeURIComponent(name)}`, undefined, null, [200]);
  }

  async setThermometer(body: ThermometerBody): Promise<ApiResult<unknown>> {
    return this.call("PUT", "/api/devices/thermometer", body, null, [200, 202, 204]);
  }

  /** `time` is HH:MM or HH:MM:SS */
  async setClock(body: ClockBody): Promise<ApiResult<unknown>> {
    return this.call("PUT", "/api/devices/clock", body, null, [200, 202, 204]);
  }

  async pressLinkButton(): Promise<ApiResult<unknown>> {
    return this.call("POST", "/api/devices/hue/linkbutton", undefined, null, [202]);
  }

  /** the room library (server/console/roomRoutes.ts); every write is the admins' */
  async rooms(): Promise<ApiResult<RoomListEntry[]>> {
    return this.call("GET", "/api/rooms", undefined, RoomListSchema, [200]);
  }

  async room(id: string): Promise<ApiResult<Scene>> {
    const result = await this.call<unknown>("GET", roomPath(id), undefined, null, [200]);
    if (!result.ok) return result;
    try {
      return { ...result, value: parseScene(result.value, "room") };
    } catch (err) {
      const error = `unexpected answer from the server (${(err as Error).message})`;
      return { ok: false, status: result.status, error, retryAfterS: null };
    }
  }

  /** a scene, or `{legacy, name, startDistance}` for a 2018 sceneConfig.js */
  async createRoom(body: unknown): Promise<ApiResult<{ id: string }>> {
    return this.call("POST", "/api/rooms", body, RoomIdSchema, [201]);
  }

  async saveRoom(id: string, scene: Scene): Promise<ApiResult<{ id: string }>> {
    return this.call("PUT", roomPath(id), scene, RoomIdSchema, [200]);
  }

  async deleteRoom(id: string): Promise<ApiResult<unknown>> {
    return this.call("DELETE", roomPath(id), undefined, null, [204]);
  }

  /** switch robot `robot` to room `room`: the robot's new state */
  async useRoom(robot: string, room: string): Promise<ApiResult<RobotState>> {
    const path = `/api/robots/${encodeURIComponent(robot)}/room`;
    return this.call("PUT", path, { room }, RobotStateSchema, [200]);
  }

  async forgetMap(room: string): Promise<ApiResult<unknown>> {
    return this.call("DELETE", `/api/maps/${encodeURIComponent(room)}`, undefined, null, [204]);
  }

  private robotPath(): string {
    return `/api/robots/${encodeURIComponent(this.robotId)}`;
  }

  private settingsPath(): string {
    return `/api/settings?robot=${encodeURIComponent(this.robotId)}`;
  }

  private remember(result: ApiResult<SessionInfo>): ApiResult<SessionInfo> {
    // Only a definite answer changes the token: a network error says nothing about the session.
    if (result.ok) this.csrfToken = result.value.csrfToken;
    else if (result.status === 401) this.csrfToken = null;
    return result;
  }

  private async call<T>(
    method: string,
    path: string,
    body: unknown,
    schema: z.ZodType<T> | null,
    okStatuses: number[],
  ): Promise<ApiResult<T>> {
    const headers: Record<string, string> = { Accept: "application/json" };
    if (body !== undefined) headers["Content-Type"] = "application/json";
    if (method !== "GET" && this.csrfToken !== null) headers["X-CSRF-Token"] = this.csrfToken;
    let response: Response;
    try {
      response = await this.fetchFn(path, {
        method,
        headers,
        credentials: "same-origin",
        body: body === undefined ? null : JSON.stringify(body),
      });
    } catch {
      return { ok: false, status: 0, error: "the server cannot be reached", retryAfterS: null };
    }
    const data: unknown = await response.json().catch(() => null);
    if (!okStatuses.includes(response.status)) return failure(response, data);
    if (schema === null) return { ok: true, status: response.status, value: data as T };
    const parsed = parseWith(schema, data);
    if (!parsed.ok) {
      const error = `unexpected answer from the server (${parsed.error})`;
      return { ok: false, status: response.status, error, retryAfterS: null };
    }
    return { ok: true, status: response.status, value: parsed.value };
  }
}

function roomPath(id: string): string {
  return `/api/rooms/${encodeURIComponent(id)}`;
}

function failure<T>(response: Response, data: unknown): ApiResult<T> {
  const parsed = ErrorBodySchema.safeParse(data);
  const error = parsed.success
    ? parsed.data.error
    : `${response.status} ${response.statusText || "error"}`.trim();
  const retry = Number.parseInt(response.headers.get("Retry-After") ?? "", 10);
  return { ok: false, status: response.status, error, retryAfterS: Number.isFinite(retry) ? retry : null };
}

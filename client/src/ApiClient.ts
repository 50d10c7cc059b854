import type { z } from "zod";
import type { ClockBody, LoginBody, ThermometerBody } from "../../shared/api.js";
import { RobotStateSchema, type RobotState } from "../../shared/state.js";
import { DEFAULT_ROBOT_ID } from "../../shared/topics.js";
import { parseWith } from "../../shared/validation.js";
import {
  CommandOutcomeSchema,
  ErrorBodySchema,
  SessionSchema,
  type CommandOutcome,
  type Session,
} from "./apiSchemas.js";

/** What a call to the console API gave: a validated body, or an error a person can read. */
export type ApiResult<T> =
  | { ok: true; status: number; value: T }
  | { ok: false; status: number; error: string; retryAfterS: number | null };

/**
 * The browser's client of the console REST API. It keeps the session's CSRF token and sends it on every
 * state-changing request; it never throws: network failures and bad bodies come back as `ok: false`.
 */
export class ApiClient {
  private csrfToken: string | null = null;

  constructor(
    private readonly robot: string = DEFAULT_ROBOT_ID,
    private readonly fetchFn: typeof fetch = (input, init) => fetch(input, init),
  ) {}

  async session(): Promise<ApiResult<Session>> {
    return this.remember(await this.call("GET", "/api/session", undefined, SessionSchema, [200]));
  }

  async login(username: string, password: string): Promise<ApiResult<Session>> {
    const body: LoginBody = { username, password };
    const result = await this.call("POST", "/api/login", body, SessionSchema, [200]);
    return this.remember(result);
  }

  async logout(): Promise<ApiResult<unknown>> {
    const result = await this.call("POST", "/api/logout", undefined, null, [200, 204]);
    this.csrfToken = null;
    return result;
  }

  /** START or STOP: 202 accepted, 409 refused with a sentence saying why. */
  async command(cmd: "start" | "stop"): Promise<ApiResult<CommandOutcome>> {
    const path = `/api/robots/${encodeURIComponent(this.robot)}/${cmd}`;
    return this.call("POST", path, undefined, CommandOutcomeSchema, [202, 409]);
  }

  async robotState(): Promise<ApiResult<RobotState>> {
    return this.call(
      "GET",
      `/api/robots/${encodeURIComponent(this.robot)}`,
      undefined,
      RobotStateSchema,
      [200],
    );
  }

  async setThermometer(body: ThermometerBody): Promise<ApiResult<unknown>> {
    return this.call("PUT", "/api/devices/thermometer", body, null, [200, 202, 204]);
  }

  /** `time` is HH:MM or HH:MM:SS */
  async setClock(body: ClockBody): Promise<ApiResult<unknown>> {
    return this.call("PUT", "/api/devices/clock", body, null, [200, 202, 204]);
  }

  private remember(result: ApiResult<Session>): ApiResult<Session> {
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

function failure<T>(response: Response, data: unknown): ApiResult<T> {
  const parsed = ErrorBodySchema.safeParse(data);
  const said = parsed.success ? (parsed.data.error ?? parsed.data.reason) : undefined;
  const error = said ?? `${response.status} ${response.statusText || "error"}`.trim();
  const retry = Number.parseInt(response.headers.get("Retry-After") ?? "", 10);
  return { ok: false, status: response.status, error, retryAfterS: Number.isFinite(retry) ? retry : null };
}

import type { Request, RequestHandler, Response } from "express";
import type passportPkg from "passport";
import { z } from "zod";
import { LoginBodySchema, SessionInfoSchema, type PublicUser, type SessionInfo } from "../../shared/api.js";
import type { Logger } from "../../shared/logger.js";
import type { ApiRegistry } from "./ApiRegistry.js";
import { issueCsrfToken } from "./csrf.js";
import type { DeviceCookies } from "./DeviceCookies.js";
import { HashQueueFullError } from "./HashLimiter.js";
import { HttpError, parseBody } from "./errors.js";

type Authenticator = InstanceType<typeof passportPkg.Passport>;

export interface AuthRoutesDeps {
  /** with the "local" strategy (passport-local) registered */
  passport: Authenticator;
  /** the login rate limiters (per address, per username, per device), ahead of the password check */
  limiters: RequestHandler[];
  /** a successful login marks its browser as the user's known device */
  devices: DeviceCookies;
  logger: Logger;
  /** called with the old session id at logout, to close that session's MQTT connections */
  onLogout: (sessionId: string) => void;
}

function toError(err: unknown): Error {
  return err instanceof Error ? err : new Error(String(err));
}

/** Run passport-local on the request; resolves with the user or null for wrong credentials. */
function authenticate(passport: Authenticator, req: Request, res: Response): Promise<PublicUser | null> {
  return new Promise((resolve, reject) => {
    const handler = passport.authenticate(
      "local",
      { session: false },
      (err: unknown, user: PublicUser | false) => (err ? reject(toError(err)) : resolve(user || null)),
    ) as (req: Request, res: Response, next: (err?: unknown) => void) => void;
    handler(req, res, (err) => reject(toError(err)));
  });
}

function login(req: Request, user: PublicUser): Promise<void> {
  // passport ≥ 0.6 regenerates the session inside req.login: a pre-login session id is never reused.
  return new Promise((resolve, reject) => req.login(user, (err) => (err ? reject(err as Error) : resolve())));
}

const ok = z.object({ ok: z.literal(true) }).strict();

/** POST /api/login (open, rate limited), GET /api/session, POST /api/logout */
export function authRoutes(api: ApiRegistry, deps: AuthRoutesDeps): void {
  api.route(
    {
      method: "post",
      path: "/login",
      tag: "session",
      summary: "Log in; sets the session cookie and gives a fresh CSRF token",
      description:
        "Failed attempts are limited per client address, per username (except from a browser that logged " +
        "in as that user before: its device cookie) and per device cookie; past a limit every attempt " +
        "answers 429 with Retry-After, whether the name exists or not. At most 2 passwords are checked at " +
        "once and 8 wait; past that 503 with Retry-After.",
      access: "public",
      body: LoginBodySchema,
      responses: {
        200: { description: "logged in", schema: SessionInfoSchema },
        401: { description: "wrong username or password", schema: z.object({ error: z.string() }) },
        403: { description: "a request from another origin", schema: z.object({ error: z.string() }) },
        429: {
          description: "too many failed logins; see Retry-After",
          schema: z.object({ error: z.string() }),
        },
        503: {
          description: "too many logins being checked at once; see Retry-After",
          schema: z.object({ error: z.string() }),
        },
      },
    },
    async (req, res) => {
      parseBody(LoginBodySchema, req.body);
      const user = await authenticate(deps.passport, req, res).catch((err: unknown) => {
        if (!(err instanceof HashQueueFullError)) throw err;
        res.set("Retry-After", String(err.retryAfterSeconds));
        deps.logger.warn({ ip: req.ip }, "login refused: the hashing queue is full");
        throw new HttpError(503, err.message);
      });
      if (!user) {
        deps.logger.warn({ ip: req.ip }, "failed login");
        throw new HttpError(401, "wrong username or password");
      }
      await login(req, user);
      deps.devices.issue(req, res, user.name);
      const info: SessionInfo = { user, csrfToken: issueCsrfToken(req) };
      deps.logger.info({ user: user.name }, "logged in");
      res.json(info);
    },
    deps.limiters,
  );

  api.route(
    {
      method: "get",
      path: "/session",
      tag: "session",
      summary: "Who is logged in, and the session's CSRF token",
      access: "user",
      responses: { 200: { description: "the session", schema: SessionInfoSchema } },
    },
    (req, res) => {
      const user = req.user as PublicUser;
      const token = req.session.csrfToken ?? issueCsrfToken(req);
      const info: SessionInfo = { user, csrfToken: token };
      res.json(info);
    },
  );

  api.route(
    {
      method: "post",
      path: "/logout",
      tag: "session",
      summary: "Log out: the session and its MQTT connections end",
      access: "user",
      responses: { 200: { description: "logged out", schema: ok } },
    },
    async (req, res) => {
      const sessionId = req.sessionID;
      const user = req.user as PublicUser | undefined;
      await new Promise<void>((resolve, reject) =>
        req.logout((err) => (err ? reject(err as Error) : resolve())),
      );
      await new Promise<void>((resolve) => req.session.destroy(() => resolve()));
      deps.onLogout(sessionId);
      deps.logger.info({ user: user?.name ?? null }, "logged out");
      res.clearCookie("ddr.sid", { httpOnly: true, sameSite: "strict", path: "/" }).json({ ok: true });
    },
  );
}

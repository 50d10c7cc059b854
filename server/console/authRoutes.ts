import { Router, type Request, type Response } from "express";
import type passportPkg from "passport";

type Authenticator = InstanceType<typeof passportPkg.Passport>;
import { LoginBodySchema, type PublicUser, type SessionInfo } from "../../shared/api.js";
import type { Logger } from "../../shared/logger.js";
import { issueCsrfToken } from "./csrf.js";
import { HttpError, parseBody } from "./errors.js";
import type { LoginLimiter } from "./LoginLimiter.js";

export interface AuthRoutesDeps {
  /** with the "local" strategy (passport-local) registered */
  passport: Authenticator;
  limiter: LoginLimiter;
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
  // passport ≥ 0.6 regenerates the session inside req.login, so a pre-login session id is never reused.
  return new Promise((resolve, reject) => req.login(user, (err) => (err ? reject(err as Error) : resolve())));
}

/** POST /api/login: the one route open to anonymous clients besides health */
export function loginRoute(deps: AuthRoutesDeps): Router {
  const router = Router();

  router.post("/login", async (req, res) => {
    const body = parseBody(LoginBodySchema, req.body);
    const ip = req.ip ?? "unknown";
    const wait = deps.limiter.retryAfterMs(ip, body.username);
    if (wait > 0) {
      const seconds = Math.ceil(wait / 1000);
      res.set("Retry-After", String(seconds));
      throw new HttpError(429, `too many failed logins; retry in ${seconds} s`);
    }
    const user = await authenticate(deps.passport, req, res);
    if (!user) {
      deps.limiter.fail(ip, body.username);
      deps.logger.warn({ ip }, "failed login");
      throw new HttpError(401, "wrong username or password");
    }
    deps.limiter.succeed(ip, body.username);
    await login(req, user);
    const info: SessionInfo = { user, csrfToken: issueCsrfToken(req) };
    deps.logger.info({ user: user.name }, "logged in");
    res.json(info);
  });

  return router;
}

/** GET /api/session, POST /api/logout: behind the login check */
export function sessionRoutes(deps: AuthRoutesDeps): Router {
  const router = Router();

  router.get("/session", (req, res) => {
    const user = req.user as PublicUser | undefined;
    if (!user) throw new HttpError(401, "not logged in");
    const token = req.session.csrfToken ?? issueCsrfToken(req);
    const info: SessionInfo = { user, csrfToken: token };
    res.json(info);
  });

  router.post("/logout", async (req, res) => {
    const sessionId = req.sessionID;
    const user = req.user as PublicUser | undefined;
    await new Promise<void>((resolve, reject) =>
      req.logout((err) => (err ? reject(err as Error) : resolve())),
    );
    await new Promise<void>((resolve) => req.session.destroy(() => resolve()));
    deps.onLogout(sessionId);
    deps.logger.info({ user: user?.name ?? null }, "logged out");
    res.clearCookie("ddr.sid").json({ ok: true });
  });

  return router;
}

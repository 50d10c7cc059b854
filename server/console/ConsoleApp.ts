import type { IncomingMessage, ServerResponse } from "node:http";
import { existsSync } from "node:fs";
import path from "node:path";
import express, { type Express, type RequestHandler } from "express";
import session from "express-session";
import passportPkg from "passport";
import { Strategy as LocalStrategy } from "passport-local";
import type { PublicUser } from "../../shared/api.js";
import type { Logger } from "../../shared/logger.js";
import type { BrowserIdentity } from "../broker/MqttBroker.js";
import type { MqttBus } from "../mqtt/MqttBus.js";
import { loginRoute, sessionRoutes } from "./authRoutes.js";
import { csrfProtection, sameOrigin } from "./csrf.js";
import { deviceRoutes } from "./deviceRoutes.js";
import { errorHandler, HttpError, notFound } from "./errors.js";
import type { LoginLimiter } from "./LoginLimiter.js";
import type { RobotDirectory } from "./RobotDirectory.js";
import { robotRoutes } from "./robotRoutes.js";
import type { UserStore } from "./UserStore.js";

export interface ConsoleAppDeps {
  users: UserStore;
  directory: RobotDirectory;
  bus: MqttBus;
  limiter: LoginLimiter;
  logger: Logger;
  sessionSecret: string;
  /** the built client (client/dist) */
  clientDir: string;
  health: () => Record<string, unknown>;
  onLogout: (sessionId: string) => void;
  replyTimeoutMs?: number;
}

export interface ConsoleApp {
  app: Express;
  /** who the WebSocket upgrade request belongs to (session cookie + same Origin), or null */
  identifyUpgrade: (req: IncomingMessage) => Promise<BrowserIdentity | null>;
}

/** Express 5 console: login (passport-local), sessions, CSRF, the REST API, and the built client. */
export function createConsoleApp(deps: ConsoleAppDeps): ConsoleApp {
  const passport = new passportPkg.Passport();
  passport.use(
    new LocalStrategy((username, password, done) => {
      deps.users.verify(username, password).then(
        (user) => done(null, user ?? false),
        (err: unknown) => done(err),
      );
    }),
  );
  passport.serializeUser((user, done) => done(null, (user as PublicUser).name));
  passport.deserializeUser((name: string, done) => done(null, deps.users.find(name) ?? false));

  const sessionMiddleware = session({
    name: "ddr.sid",
    secret: deps.sessionSecret,
    resave: false,
    saveUninitialized: false,
    rolling: true,
    cookie: { httpOnly: true, sameSite: "strict", secure: "auto", maxAge: 8 * 3600 * 1000 },
  });

  const app = express();
  app.disable("x-powered-by");
  app.use(express.json({ limit: "16kb" }));
  app.get("/api/health", (_req, res) => {
    res.json({ ok: true, ...deps.health() });
  });
  const api = express.Router();
  api.use(sessionMiddleware, passport.initialize(), passport.session() as RequestHandler);
  const authDeps = { passport, limiter: deps.limiter, logger: deps.logger, onLogout: deps.onLogout };
  // Order matters: login is open (Origin still checked); everything else answers 401 without a session
  // before the CSRF check answers 403 without the token.
  api.use(sameOrigin);
  api.use(loginRoute(authDeps));
  const requireUser: RequestHandler = (req, _res, next) =>
    req.user ? next() : next(new HttpError(401, "log in first"));
  api.use(requireUser);
  api.use(csrfProtection());
  api.use(sessionRoutes(authDeps));
  api.use(
    "/robots",
    robotRoutes({ bus: deps.bus, directory: deps.directory, replyTimeoutMs: deps.replyTimeoutMs ?? 5000 }),
  );
  api.use("/devices", deviceRoutes({ bus: deps.bus, directory: deps.directory, confirmTimeoutMs: 3000 }));
  api.use(notFound);
  app.use("/api", api);

  const index = path.join(deps.clientDir, "index.html");
  app.use(express.static(deps.clientDir, { index: false }));
  // Page routes of the one-page client get index.html; a missing asset (a path with an extension) is a 404.
  app.get("/{*path}", (req, res, next) => {
    if (path.extname(req.path) !== "") return next();
    if (!existsSync(index)) {
      res.status(503).type("text/plain").send("The client is not built: run `npm run build:client`.");
      return;
    }
    res.sendFile(index);
  });
  app.use(notFound);
  app.use(errorHandler(deps.logger));

  const identifyUpgrade = (req: IncomingMessage): Promise<BrowserIdentity | null> =>
    new Promise((resolve) => {
      const origin = req.headers.origin;
      const host = req.headers.host;
      if (origin !== undefined && new URL(origin).host !== host) return resolve(null);
      const res = {} as ServerResponse;
      sessionMiddleware(req as express.Request, res as express.Response, () => {
        const r = req as express.Request;
        const name = (r.session as { passport?: { user?: string } } | undefined)?.passport?.user;
        const user = name ? deps.users.find(name) : null;
        resolve(user ? { user: user.name, sessionId: r.sessionID } : null);
      });
    });

  return { app, identifyUpgrade };
}

import type { IncomingMessage, ServerResponse } from "node:http";
import { existsSync } from "node:fs";
import path from "node:path";
import express, { Router, type Express, type RequestHandler } from "express";
import session from "express-session";
import passportPkg from "passport";
import { Strategy as LocalStrategy } from "passport-local";
import { z } from "zod";
import type { PublicUser } from "../../shared/api.js";
import type { Clock } from "../../shared/clock.js";
import type { Logger } from "../../shared/logger.js";
import { rejectedInput, type RejectedInput } from "../../shared/rejectedInput.js";
import { COMMAND_REPLY_MS } from "../../shared/staleCommand.js";
import type { BrowserIdentity } from "../broker/MqttBroker.js";
import { RejectedCountsSchema } from "../health/RejectedCountsSchema.js";
import type { MqttBus } from "../mqtt/MqttBus.js";
import { DOCS_STYLE_HASH, renderDocsPage } from "./apiDocsPage.js";
import { ApiRegistry, type Access } from "./ApiRegistry.js";
import { authRoutes } from "./authRoutes.js";
import { csrfProtection, sameOrigin } from "./csrf.js";
import { deviceRoutes } from "./deviceRoutes.js";
import { errorHandler, HttpError, notFound } from "./errors.js";
import { DeviceCookies } from "./DeviceCookies.js";
import { HashLimiter, type HashLimiterOptions } from "./HashLimiter.js";
import { historyRoutes } from "./historyRoutes.js";
import { RECORDINGS_PATH, recordingRoutes, type RecordingRoutesDeps } from "./recordingRoutes.js";
import { HostAllowList } from "./HostAllowList.js";
import { loginRateLimit } from "./loginRateLimit.js";
import { buildOpenApi } from "./openapi.js";
import type { RobotDirectory } from "./RobotDirectory.js";
import { robotRoutes } from "./robotRoutes.js";
import { roomRoutes } from "./roomRoutes.js";
import type { RoomLibrary } from "../rooms/RoomLibrary.js";
import type { RunHistory } from "./RunHistory.js";
import { docsPagePolicy, securityHeaders } from "./securityHeaders.js";
import type { SettingsStore } from "./SettingsStore.js";
import { settingsRoutes } from "./settingsRoutes.js";
import type { SqliteSessionStore } from "./SqliteSessionStore.js";
import { userRoutes } from "./userRoutes.js";
import type { UserStore } from "./UserStore.js";

export interface ConsoleAppDeps {
  users: UserStore;
  sessions: SqliteSessionStore;
  directory: RobotDirectory;
  history: RunHistory;
  /** recordings: a run's file, import, verify, compare strategies (docs/replay.md) */
  recordings?: RecordingRoutesDeps;
  settings: SettingsStore;
  bus: Pick<MqttBus, "publish">;
  logger: Logger;
  /** the wall clock: login rate-limit windows and reply waits run on it */
  wallClock: Clock;
  sessionSecret: string;
  /** idle timeout: a session ends this long after its last request */
  idleMs: number;
  /** the robot the settings routes mean when no ?robot= is given */
  robotId: string;
  /** the built client (client/dist) */
  clientDir: string;
  /** trust X-Forwarded-* from a reverse proxy on this host (TLS terminated there) */
  trustProxy: boolean;
  version: string;
  health: () => Record<string, unknown>;
  /** the input refused, shown by /api/health; default this process's registry */
  rejectedInput?: RejectedInput;
  /** a session ended at logout: close its MQTT connections */
  onLogout: (sessionId: string) => void;
  /**
   * how long a command waits for the cleaner's answer, ms; default COMMAND_REPLY_MS, which the cleaner's
   * refusal of late commands assumes (shared/staleCommand.ts)
   */
  replyTimeoutMs?: number;
  /** the kind of robot the cleaners drive (config ROBOT): a physical one cannot be carried back; default virtual */
  robotKind?: "virtual" | "physical";
  /** the room library */
  rooms: RoomLibrary;
  /** MAPS_DIR, for DELETE /api/maps/{room}; default ./maps */
  mapsDir?: string;
  /** the host names requests may name (DNS rebinding); default the loopback names */
  allowedHosts?: HostAllowList;
  /** login limits (defaults: 5 failures per username, 20 per address, 10 per device cookie, in 15 minutes) */
  loginLimits?: { perUser?: number; perIp?: number; perDevice?: number; windowMs?: number };
  /** the login's hashing bounds (defaults: 2 at once, 8 waiting, Retry-After 5 s) */
  hashLimits?: Partial<HashLimiterOptions>;
  /** wraps the password check of a login (tests hold it, to control how many hashes run at once) */
  wrapLoginCheck?: (check: LoginCheck) => LoginCheck;
}

/** A login's password check: the user when the password is right, else null (one hash either way). */
export type LoginCheck = (name: string, password: string) => Promise<PublicUser | null>;

export interface ConsoleApp {
  app: Express;
  /** the /api router, every REST route on it (tests compare it with the OpenAPI document) */
  apiRouter: Router;
  openApi: Record<string, unknown>;
  /** who the WebSocket upgrade request belongs to (session cookie + same Origin), or null */
  identifyUpgrade: (req: IncomingMessage) => Promise<BrowserIdentity | null>;
}

const HealthSchema = z.object({ ok: z.literal(true), rejected: RejectedCountsSchema }).loose();

/**
 * Express 5 console: helmet, login (passport-local), SQLite sessions, CSRF, the REST API with its OpenAPI
 * document, and the built client.
 */
export function createConsoleApp(deps: ConsoleAppDeps): ConsoleApp {
  const passport = new passportPkg.Passport();
  const hashing = new HashLimiter({
    maxConcurrent: 2,
    maxQueued: 8,
    retryAfterSeconds: 5,
    ...deps.hashLimits,
  });
  const plainCheck: LoginCheck = (name, password) => deps.users.verify(name, password);
  const check = deps.wrapLoginCheck ? deps.wrapLoginCheck(plainCheck) : plainCheck;
  passport.use(
    new LocalStrategy((username, password, done) => {
      hashing
        .run(() => check(username, password))
        .then(
          (user) => done(null, user ?? false),
          (err: unknown) => done(err),
        );
    }),
  );
  passport.serializeUser((user, done) => done(null, (user as PublicUser).name));
  // Read on every request, so a removed user or a changed role takes effect at once.
  passport.deserializeUser((name: string, done) => done(null, deps.users.find(name) ?? false));

  const sessionMiddleware = session({
    name: "ddr.sid",
    secret: deps.sessionSecret,
    store: deps.sessions,
    resave: false,
    saveUninitialized: false,
    rolling: true, // the idle timeout restarts at every request
    unset: "destroy",
    cookie: { httpOnly: true, sameSite: "strict", secure: "auto", maxAge: deps.idleMs, path: "/" },
  });

  const app = express();
  app.disable("x-powered-by");
  if (deps.trustProxy) app.set("trust proxy", "loopback");
  const hosts = deps.allowedHosts ?? new HostAllowList(["localhost", "127.0.0.1", "::1"]);
  app.use(hosts.middleware());
  app.use(securityHeaders());
  // A room (a scene, a 2018 sceneConfig.js) can be larger than any other body; everything else stays small,
  // but run files (POST /api/recordings), bigger still: that route parses its own body, after the admin check.
  const roomBody = express.json({ limit: "1mb" });
  const smallBody = express.json({ limit: "16kb" });
  app.use((req, res, next) => {
    if (req.method === "POST" && req.path === RECORDINGS_PATH) return next();
    (req.path.startsWith("/api/rooms") ? roomBody : smallBody)(req, res, next);
  });

  const apiRouter = Router();
  // Answers about users, sessions and robots are never for a cache (a shared proxy's or the browser's).
  apiRouter.use((_req, res, next) => {
    res.set("Cache-Control", "no-store");
    next();
  });
  apiRouter.use(sessionMiddleware, passport.initialize(), passport.session() as RequestHandler);
  apiRouter.use(sameOrigin);
  const requireUser: RequestHandler = (req, _res, next) =>
    req.user ? next() : next(new HttpError(401, "log in first"));
  const requireAdmin: RequestHandler = (req, _res, next) =>
    (req.user as PublicUser | undefined)?.role === "admin"
      ? next()
      : next(new HttpError(403, "this needs the admin role"));
  // 401 without a session comes before 403 without the CSRF token, which comes before the role check.
  const guards: Record<Access, RequestHandler[]> = {
    public: [],
    user: [requireUser, csrfProtection()],
    admin: [requireUser, csrfProtection(), requireAdmin],
  };
  const api = new ApiRegistry(apiRouter, guards);

  api.route(
    {
      method: "get",
      path: "/health",
      tag: "system",
      summary: "Whether the console runs, its roles, the robots' phases and the input it refused",
      access: "public",
      responses: { 200: { description: "running", schema: HealthSchema } },
    },
    (_req, res) => {
      res.json({ ok: true, ...deps.health(), rejected: (deps.rejectedInput ?? rejectedInput).snapshot() });
    },
  );
  const devices = new DeviceCookies(deps.sessionSecret);
  const limiters = loginRateLimit({
    clock: deps.wallClock,
    logger: deps.logger,
    devices,
    ...deps.loginLimits,
  });
  authRoutes(api, { passport, limiters, devices, logger: deps.logger, onLogout: deps.onLogout });
  const replyTimeoutMs = deps.replyTimeoutMs ?? COMMAND_REPLY_MS;
  robotRoutes(api, { bus: deps.bus, directory: deps.directory, wallClock: deps.wallClock, replyTimeoutMs });
  roomRoutes(api, {
    bus: deps.bus,
    directory: deps.directory,
    wallClock: deps.wallClock,
    replyTimeoutMs,
    robotKind: deps.robotKind ?? "virtual",
    library: deps.rooms,
    mapsDir: deps.mapsDir ?? "maps",
  });
  historyRoutes(api, { history: deps.history });
  recordingRoutes(api, deps.recordings ?? null);
  settingsRoutes(api, { settings: deps.settings, robotId: deps.robotId });
  userRoutes(api, {
    users: deps.users,
    endSessionsOf: (name, except) => deps.sessions.endSessionsOf(name, except),
    logger: deps.logger,
  });
  deviceRoutes(api, { bus: deps.bus, directory: deps.directory, confirmTimeoutMs: 3000 });

  // The document describes itself too: it is built after these two are registered.
  let openApi: Record<string, unknown> = {};
  let docsPage = "";
  api.route(
    {
      method: "get",
      path: "/openapi.json",
      tag: "system",
      summary: "This API as an OpenAPI 3.1 document",
      access: "public",
      responses: { 200: { description: "the document", schema: z.object({ openapi: z.string() }).loose() } },
    },
    (_req, res) => {
      res.json(openApi);
    },
  );
  api.route(
    {
      method: "get",
      path: "/docs",
      tag: "system",
      summary: "This API as a page to read",
      access: "public",
      responses: { 200: { description: "the page", contentType: "text/html" } },
    },
    (_req, res) => {
      res.setHeader("Content-Security-Policy", docsPagePolicy(DOCS_STYLE_HASH));
      res.type("html").send(docsPage);
    },
  );
  openApi = buildOpenApi(api.routes, deps.version);
  docsPage = renderDocsPage(openApi);

  apiRouter.use(requireUser, notFound); // an unknown route: 401 without a session, 404 with one
  app.use("/api", apiRouter);

  const index = path.join(deps.clientDir, "index.html");
  app.use(express.static(deps.clientDir, { index: false }));
  // Page routes of the one-page client get index.html; a missing asset (a path with an extension) is a 404.
  app.get("/{*path}", (req, res, next) => {
    if (path.extname(req.path) !== "" || req.path === "/mqtt") return next();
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
      if (!hosts.allows(req.headers.host) || !sameOriginUpgrade(req)) return resolve(null);
      const res = {} as ServerResponse;
      sessionMiddleware(req as express.Request, res as express.Response, (err?: unknown) => {
        if (err) return resolve(null);
        const r = req as express.Request;
        const name = (r.session as { passport?: { user?: string } } | undefined)?.passport?.user;
        const user = name ? deps.users.find(name) : null;
        resolve(user ? { user: user.name, sessionId: r.sessionID } : null);
      });
    });

  return { app, apiRouter, openApi, identifyUpgrade };
}

/** A browser's WebSocket handshake carries Origin: it must be this very host (no cross-site hijacking). */
function sameOriginUpgrade(req: IncomingMessage): boolean {
  const origin = req.headers.origin;
  if (origin === undefined) return true; // not a browser; the session cookie still has to be valid
  try {
    return new URL(origin).host === req.headers.host;
  } catch {
    return false;
  }
}

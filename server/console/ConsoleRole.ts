import http from "node:http";
import { readFileSync } from "node:fs";
import type { AddressInfo } from "node:net";
import os from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";
import type { Clock, Timer } from "../../shared/clock.js";
import type { Logger } from "../../shared/logger.js";
import type { RuntimeSettings } from "../../shared/settings.js";
import type { MqttBroker } from "../broker/MqttBroker.js";
import type { MqttBus } from "../mqtt/MqttBus.js";
import { BrowserBridge } from "./BrowserBridge.js";
import { consoleDatabaseFile, openConsoleDatabase, type Db } from "./ConsoleDatabase.js";
import { createConsoleApp, type ConsoleApp, type ConsoleAppDeps } from "./ConsoleApp.js";
import { HostAllowList } from "./HostAllowList.js";
import { RobotDirectory } from "./RobotDirectory.js";
import { RunHistory } from "./RunHistory.js";
import { RecordingStore } from "../replay/RecordingStore.js";
import { StrategyComparer } from "../replay/StrategyComparer.js";
import { SettingsStore } from "./SettingsStore.js";
import { SqliteSessionStore } from "./SqliteSessionStore.js";
import type { ScryptCost } from "./passwords.js";
import { UserStore } from "./UserStore.js";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..", "..");

export interface ConsoleRoleOptions {
  dataDir: string;
  /** the run recordings (DATA_DIR/recordings): the recording routes and the history's links to them */
  recordings?: RecordingStore;
  host: string;
  port: number;
  robotId: string;
  /** the fleet (ROBOTS): the console lists and bridges these robots only */
  robots: readonly string[];
  /** the first admin's password when there are no users yet; unset: random, told to `announce` */
  adminPassword: string | undefined;
  announce: (line: string) => void;
  idleMinutes: number;
  trustProxy: boolean;
  sessionSecret: string;
  /** the console's MQTT connection (the console's account) */
  bus: MqttBus;
  /**
   * the embedded broker, when it runs in this process: it serves MQTT over WebSocket at /mqtt; null (the
   * broker is external): a BrowserBridge from it serves /mqtt instead
   */
  broker: MqttBroker | null;
  /** real time for people: idle timeouts, rate-limit windows, reply waits, the history's dates */
  wallClock: Clock;
  logger: Logger;
  /** the runtime settings in force until an admin changes them (from the config) */
  defaults: RuntimeSettings;
  clientDir: string;
  health: (directory: RobotDirectory) => Record<string, unknown>;
  replyTimeoutMs?: number;
  robotKind?: ConsoleAppDeps["robotKind"];
  rooms: ConsoleAppDeps["rooms"];
  mapsDir?: string;
  /** scrypt cost of new password hashes; default the strong one (tests pass a cheap one) */
  passwordCost?: ScryptCost;
  loginLimits?: ConsoleAppDeps["loginLimits"];
  wrapLoginCheck?: ConsoleAppDeps["wrapLoginCheck"];
  /** ALLOWED_HOSTS; unset: the local names and the addresses the console listens on */
  allowedHosts?: string[];
}

export interface ConsoleRole {
  url: string;
  /** the product's version (package.json) */
  version: string;
  port: number;
  app: ConsoleApp;
  directory: RobotDirectory;
  history: RunHistory;
  users: UserStore;
  sessions: SqliteSessionStore;
  stop(): Promise<void>;
}

/** How often expired sessions are deleted and their MQTT connections closed (wall-clock ms). */
const SWEEP_MS = 30_000;

/**
 * The console role: its SQLite file (users, sessions, history, settings), the robot directory and the run
 * history fed by the state stream, the Express app on its HTTP server, and MQTT over WebSocket at /mqtt on
 * the same port (from the embedded broker, or bridged from an external one). `stop()` closes all of it.
 */
export async function startConsoleRole(opts: ConsoleRoleOptions): Promise<ConsoleRole> {
  const log = opts.logger;
  const now = () => opts.wallClock.now();
  const db: Db = openConsoleDatabase(consoleDatabaseFile(opts.dataDir));
  let sweeper: Timer | null = null;
  let server: http.Server | null = null;
  const { broker, bridge } = browserBroker(opts);
  try {
    const users = new UserStore(db, now, opts.passwordCost);
    const imported = users.importLegacyFile(path.join(opts.dataDir, "users.json"));
    if (imported > 0) log.info({ users: imported }, "imported users.json into console.db");
    const created = await users.ensureAdmin(opts.adminPassword);
    if (created?.generated)
      opts.announce(
        `first start: created user admin with password ${created.password} (shown once; change it later)`,
      );

    await bridge?.start();
    const closeSockets = (sid: string) => broker.closeSession(sid);
    const idleMs = opts.idleMinutes * 60_000;
    const sessions = new SqliteSessionStore(db, opts.wallClock, idleMs, closeSockets);
    const directory = new RobotDirectory(opts.bus, opts.wallClock, log, opts.robots);
    const store = opts.recordings ?? null;
    const history = new RunHistory(
      db,
      now,
      log.child({ part: "history" }),
      (name) => store?.hasSync(name) ?? false,
      (robot, runStarted) => RecordingStore.nameOf(robot, runStarted),
    );
    const comparer = store
      ? new StrategyComparer({
          history,
          store,
          rooms: opts.rooms,
          robotId: opts.robotId,
          wallNow: now,
          logger: log.child({ part: "compare" }),
        })
      : null;
    directory.onState((state) => history.observe(state));
    await directory.start();
    const settings = new SettingsStore(db, opts.bus, opts.defaults, now, log.child({ part: "settings" }));
    await settings.start();

    const app = createConsoleApp({
      users,
      sessions,
      directory,
      history,
      ...(store && comparer ? { recordings: { history, store, comparer } } : {}),
      settings,
      bus: opts.bus,
      logger: log,
      wallClock: opts.wallClock,
      sessionSecret: opts.sessionSecret,
      idleMs,
      robotId: opts.robotId,
      clientDir: opts.clientDir,
      trustProxy: opts.trustProxy,
      version: packageVersion(),
      health: () => opts.health(directory),
      onLogout: closeSockets,
      ...(opts.replyTimeoutMs !== undefined ? { replyTimeoutMs: opts.replyTimeoutMs } : {}),
      ...(opts.robotKind ? { robotKind: opts.robotKind } : {}),
      rooms: opts.rooms,
      ...(opts.mapsDir ? { mapsDir: opts.mapsDir } : {}),
      ...(opts.loginLimits ? { loginLimits: opts.loginLimits } : {}),
      ...(opts.wrapLoginCheck ? { wrapLoginCheck: opts.wrapLoginCheck } : {}),
      allowedHosts: opts.allowedHosts
        ? new HostAllowList(opts.allowedHosts)
        : HostAllowList.forBind(opts.host, { hostname: os.hostname(), interfaces: os.networkInterfaces() }),
    });

    const httpServer = http.createServer(app.app);
    server = httpServer;
    broker.attachWebSocket(httpServer, "/mqtt", app.identifyUpgrade);
    await new Promise<void>((resolve, reject) => {
      httpServer.once("error", reject);
      httpServer.listen(opts.port, opts.host, () => resolve());
    });
    const port = (httpServer.address() as AddressInfo).port;

    // Sessions that expired (idle) or whose user was removed, possibly by `npm run user` in another
    // process, lose their MQTT connections too.
    sweeper = opts.wallClock.interval(SWEEP_MS, () => {
      try {
        sessions.sweep();
        for (const sid of broker.sessionIds()) {
          const user = sessions.userOf(sid);
          if (!user || !users.find(user)) closeSockets(sid);
        }
      } catch (err) {
        log.warn({ err: (err as Error).message }, "session sweep failed");
      }
    });

    const stop = async () => {
      await comparer?.idle();
      sweeper?.cancel();
      sweeper = null;
      // first the browsers' upgraded sockets, which the HTTP server does not close and would wait for
      if (bridge) await bridge.stop();
      else broker.closeWebSockets();
      await new Promise<void>((resolve) => {
        httpServer.closeAllConnections();
        httpServer.close(() => resolve());
      });
      db.close();
    };
    return {
      url: `http://127.0.0.1:${port}`,
      version: packageVersion(),
      port,
      app,
      directory,
      history,
      users,
      sessions,
      stop,
    };
  } catch (err) {
    sweeper?.cancel();
    server?.close();
    await bridge?.stop();
    db.close();
    throw err;
  }
}

/** Who serves the browsers' live view at /mqtt: the embedded broker, or a bridge from the external one. */
function browserBroker(opts: ConsoleRoleOptions): { broker: MqttBroker; bridge: BrowserBridge | null } {
  if (opts.broker) return { broker: opts.broker, bridge: null };
  const bridge = new BrowserBridge({
    bus: opts.bus,
    robots: opts.robots,
    logger: opts.logger.child({ part: "browser-bridge" }),
  });
  return { broker: bridge.broker, bridge };
}

function packageVersion(): string {
  try {
    return (JSON.parse(readFileSync(path.join(ROOT, "package.json"), "utf8")) as { version: string }).version;
  } catch {
    return "0.0.0";
  }
}

import { randomBytes } from "node:crypto";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { RealClock, type Clock } from "../shared/clock.js";
import type { Logger } from "../shared/logger.js";
import type { Scene } from "../shared/scene.js";
import { topics } from "../shared/topics.js";
import { loadSceneFileWithWarnings } from "../sim/sceneLoader.js";
import type { SimRunner } from "../sim/SimRunner.js";
import { MqttBroker, type Credential } from "./broker/MqttBroker.js";
import type { CleanerServiceOptions } from "./cleaner/CleanerService.js";
import { ConfigError, loadConfig, type Config, type Role } from "./config.js";
import {
  SERVICE_PUBLISH,
  SERVICE_ROLES,
  SERVICE_SUBSCRIBE,
  type ServiceRole,
} from "./broker/serviceAccounts.js";
import { startConsoleRole } from "./console/ConsoleRole.js";
import type { ScryptCost } from "./console/passwords.js";
import { loadOrCreateSecrets } from "./credentials.js";
import { startDevicesRole } from "./devices/DevicesRole.js";
import { Presence } from "./fleet/Presence.js";
import {
  startCleaner,
  startRobotLink,
  startSim,
  type PartsContext,
  type RobotPlan,
} from "./fleet/RobotParts.js";
import { createLogger } from "./logger.js";
import { MqttBus } from "./mqtt/MqttBus.js";
import { loadTlsFiles } from "./mqtt/tlsFiles.js";
import { Traffic } from "./mqtt/Traffic.js";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");

export interface SystemOptions {
  /** the time every component runs on; default a RealClock at SIM_SPEED */
  clock?: Clock;
  logger?: Logger;
  /** where the first admin's generated password is told (default: the logger) */
  announce?: (line: string) => void;
  /** the console's time for people (idle timeout, login limits, reply waits); default the real clock */
  wallClock?: Clock;
  /**
   * ms of clock time between the sim's ticks: how often snapshots go out and collisions are noticed (motion
   * ends are exact anyway); default SimRunner's 50. Fast simulations raise it.
   */
  simTickMs?: number;
  /** ms of clock time between the cleaner's timer checks (sensor and move timeouts); default 250 */
  cleanerTickMs?: number;
  /** told how long each cleaner session step took (npm run simulate's planner timings) */
  onCleanerStep?: CleanerServiceOptions["onStep"];
  /** the console's scrypt cost for new password hashes; default the strong STRONG_SCRYPT (tests: cheap) */
  passwordCost?: ScryptCost;
}

export interface System {
  config: Config;
  clock: Clock;
  /** http://127.0.0.1:PORT of the console, when this process runs it */
  url: string;
  /** `sim`: the first robot's sim port; `sims`: every robot's whose sim runs here */
  ports: { http: number; mqtt: number; sim: number; sims: Record<string, number>; hueMock: number | null };
  /** messages on their way between this process's components (tests move virtual time only at 0) */
  traffic: Traffic;
  /** the first robot's sim, when this process runs the sims */
  sim: SimRunner | null;
  /** every robot's sim that runs in this process, by robot id */
  sims: ReadonlyMap<string, SimRunner>;
  /**
   * A new started MQTT connection, closed by stop() (tools and tests): with `as`, that role's account (and
   * its publish rights); without, an account of this process only (any topic; never written to disk).
   */
  connectBus(component: string, as?: ServiceRole): Promise<MqttBus>;
  stop(): Promise<void>;
}

interface Stoppable {
  name: string;
  stop(): Promise<void> | void;
}

/**
 * The composition root: builds every component of the roles in config from the validated config, wires
 * them, and starts them in dependency order (broker, sims, devices, cleaners, robot adapters, console).
 * Each robot of ROBOTS gets its own sim, cleaner, blinker and adapter (server/fleet/RobotParts.ts); every
 * component's MQTT connection has a retained last will on its presence topic. `stop()` closes them in
 * reverse and leaves no timer or socket behind.
 */
export async function startSystem(
  overrides: Partial<Config> = {},
  options: SystemOptions = {},
): Promise<System> {
  const config = loadConfig({}, overrides);
  return bootSystem(config, options);
}

export async function bootSystem(config: Config, options: SystemOptions = {}): Promise<System> {
  const log = options.logger ?? createLogger(config.logLevel);
  const clock = options.clock ?? new RealClock(config.simSpeed);
  const wallClock = options.wallClock ?? new RealClock(1);
  const has = (role: Role) => config.roles.includes(role);
  const running: Stoppable[] = [];
  const ports: System["ports"] = { http: 0, mqtt: 0, sim: config.simPort, sims: {}, hueMock: null };
  const sims = new Map<string, SimRunner>();
  const traffic = new Traffic();

  const stop = async () => {
    for (const part of running.reverse()) {
      try {
        await part.stop();
      } catch (err) {
        log.warn({ component: part.name, err: (err as Error).message }, "stop failed");
      }
    }
    running.length = 0;
  };

  try {
    const secrets = await loadOrCreateSecrets(config.dataDir);
    const tls = await loadTlsFiles(config);
    // MQTT_USERNAME/MQTT_PASSWORD: one account for every role (an external broker's ACL is its own affair).
    // Otherwise each role has its own, allowed to publish only its topics; tools and tests in this process
    // get one more, which lives in memory only.
    const single: Credential | null =
      config.mqttUsername && config.mqttPassword
        ? { username: config.mqttUsername, password: config.mqttPassword }
        : null;
    const toolsAccount: Credential = {
      username: `ddr-tools-${randomBytes(4).toString("hex")}`,
      password: randomBytes(24).toString("base64url"),
    };
    const accountOf = (role: ServiceRole | null): Credential =>
      single ?? (role ? secrets.services[role] : toolsAccount);

    const plans = await planFleet(config, log);

    const nonce = randomBytes(3).toString("hex");
    let broker: MqttBroker | null = null;
    if (has("broker") && !config.mqttUrl) {
      broker = new MqttBroker({
        host: config.mqttHost,
        port: config.mqttPort,
        logger: log.child({ component: "broker" }),
        credentials: [
          ...(single ? [single] : []),
          ...SERVICE_ROLES.map((role) => ({
            ...secrets.services[role],
            publish: SERVICE_PUBLISH[role],
            subscribe: SERVICE_SUBSCRIBE[role],
          })),
          toolsAccount,
        ],
        traffic: { traffic, tracked: (id) => id.endsWith(`-${nonce}`) },
      });
      ports.mqtt = await broker.start();
      running.push({ name: "broker", stop: () => broker?.stop() });
    }
    const mqttUrl = config.mqttUrl ?? `mqtt://127.0.0.1:${ports.mqtt || config.mqttPort}`;
    const connect = async (component: string, role: ServiceRole | null, presence?: Presence) => {
      const account = accountOf(role);
      const b = new MqttBus({
        url: mqttUrl,
        clientId: `ddr-${component}-${nonce}`,
        username: account.username,
        password: account.password,
        logger: log.child({ component, part: "mqtt" }),
        traffic,
        ...(presence ? { will: presence.will() } : {}),
        ...(tls ? { tls } : {}),
      });
      await b.start();
      running.push({
        name: `${component}-mqtt`,
        stop: async () => {
          presence?.offline(b);
          await b.stop();
        },
      });
      return b;
    };
    const connectBus = (component: string, as?: ServiceRole) => connect(component, as ?? null);
    const parts: PartsContext = {
      config,
      clock,
      log,
      traffic,
      connect,
      onStop: (name, stopPart) => running.push({ name, stop: stopPart }),
      ...(options.simTickMs !== undefined ? { simTickMs: options.simTickMs } : {}),
      ...(options.cleanerTickMs !== undefined ? { cleanerTickMs: options.cleanerTickMs } : {}),
      ...(options.onCleanerStep ? { onCleanerStep: options.onCleanerStep } : {}),
    };

    if (has("sim"))
      for (const [i, plan] of plans.entries()) {
        const sim = await startSim(parts, plan, simPortOf(config, i));
        sims.set(plan.robot, sim.runner);
        ports.sims[plan.robot] = sim.port;
      }
    const firstRobot = plans[0]?.robot ?? config.robotId;
    if (ports.sims[firstRobot] !== undefined) ports.sim = ports.sims[firstRobot];

    if (has("devices")) {
      const presence = Presence.ofHouse("devices", clock);
      const devicesBus = await connect("devices", "devices", presence);
      const devices = await startDevicesRole({
        config,
        bus: devicesBus,
        clock,
        logger: log,
        realTimeOfDayMs: realTimeOfDayMs(),
        traffic,
      });
      running.push(...devices.components);
      ports.hueMock = devices.hueMockPort;
      await presence.online(devicesBus);
    }

    if (has("cleaner")) for (const plan of plans) await startCleaner(parts, plan);

    // A physical robot implements ddr/{robot}/move and ddr/{robot}/event itself (docs/physical-robot.md).
    if (has("robot") && config.robot === "virtual") {
      const host = config.simHost === "0.0.0.0" ? "127.0.0.1" : config.simHost;
      for (const [i, plan] of plans.entries()) {
        const port = ports.sims[plan.robot] ?? simPortOf(config, i);
        if (port === 0)
          throw new ConfigError(
            "SIM_PORT: 0 (a random port) works only when the sim runs in the same process (ROLES=robot,sim)",
          );
        await startRobotLink(parts, plan, host, port);
      }
    }

    let url = "";
    if (has("console")) {
      const consoleLog = log.child({ component: "console" });
      const presence = Presence.ofHouse("console", clock);
      const consoleBus = await connect("console", "console", presence);
      const role = await startConsoleRole({
        dataDir: config.dataDir,
        host: config.host,
        port: config.port,
        robotId: config.robotId,
        adminPassword: config.adminPassword,
        announce: options.announce ?? ((l: string) => consoleLog.warn(l)),
        idleMinutes: config.sessionIdleMinutes,
        trustProxy: config.trustProxy,
        ...(config.allowedHosts ? { allowedHosts: config.allowedHosts } : {}),
        sessionSecret: secrets.sessionSecret,
        bus: consoleBus,
        broker,
        wallClock,
        logger: consoleLog,
        defaults: {
          maxTemperature: config.maxTemperature,
          window: { from: config.windowFrom, to: config.windowTo },
          startDistance: config.startDistance,
          sensorTimeoutMs: config.sensorTimeoutMs,
          blinkMs: config.blinkMs,
          strategy: config.strategy,
          useMap: config.useMap,
        },
        clientDir: path.join(ROOT, "client", "dist"),
        ...(options.passwordCost ? { passwordCost: options.passwordCost } : {}),
        health: (directory) => ({
          roles: config.roles,
          robots: directory
            .list()
            .map((s) => ({ robot: s.robot, phase: s.phase, presence: directory.presenceOf(s.robot) })),
          presence: directory.house(),
        }),
      });
      running.push({ name: "console", stop: () => role.stop() });
      ports.http = role.port;
      url = role.url;
      await presence.online(consoleBus);
      consoleLog.info(
        { url: `http://localhost:${ports.http}`, robot: topics.state(config.robotId) },
        "console ready",
      );
    }

    return { config, clock, url, ports, traffic, sim: sims.get(firstRobot) ?? null, sims, connectBus, stop };
  } catch (err) {
    await stop();
    throw err;
  }
}

/** Each robot of ROBOTS with its scene (SCENES, loaded once per file). */
async function planFleet(config: Config, log: Logger): Promise<RobotPlan[]> {
  const scenes = new Map<string, Scene>();
  const plans: RobotPlan[] = [];
  for (const [i, robot] of config.robots.entries()) {
    const file = path.resolve(ROOT, config.scenes[i] ?? config.scene);
    let scene = scenes.get(file);
    if (!scene) {
      const loaded = await loadSceneFileWithWarnings(file);
      for (const warning of loaded.warnings) log.warn({ component: "sim", scene: file }, warning);
      scene = loaded.scene;
      scenes.set(file, scene);
    }
    plans.push({ robot, scene });
  }
  return plans;
}

/** Robot i's sim listens on SIM_PORT+i; SIM_PORT=0 gives every sim a random port. */
function simPortOf(config: Config, index: number): number {
  if (config.simPort === 0) return 0;
  const port = config.simPort + index;
  if (port > 65535)
    throw new ConfigError(`SIM_PORT: ${config.simPort} + ${config.robots.length} robots goes past 65535`);
  return port;
}

/** The real local time of day, ms since midnight: the composition root is where the real world enters. */
function realTimeOfDayMs(): number {
  const d = new Date();
  return ((d.getHours() * 60 + d.getMinutes()) * 60 + d.getSeconds()) * 1000;
}

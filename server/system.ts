import { randomBytes } from "node:crypto";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { RealClock, type Clock } from "../shared/clock.js";
import type { Logger } from "../shared/logger.js";
import { roomInfo } from "../shared/scene.js";
import { topics } from "../shared/topics.js";
import { loadSceneFileWithWarnings } from "../sim/sceneLoader.js";
import { SimRunner } from "../sim/SimRunner.js";
import { SimTcpServer } from "../sim/SimTcpServer.js";
import { SimViewerPublisher } from "../sim/SimViewerPublisher.js";
import { World } from "../sim/World.js";
import { MqttBroker, type Credential } from "./broker/MqttBroker.js";
import { Blinker } from "./cleaner/Blinker.js";
import { CleanerService, type CleanerServiceOptions } from "./cleaner/CleanerService.js";
import { MapStore } from "./cleaner/MapStore.js";
import { loadConfig, type Config, type Role } from "./config.js";
import {
  roleOfComponent,
  SERVICE_PUBLISH,
  SERVICE_ROLES,
  type ServiceRole,
} from "./broker/serviceAccounts.js";
import { startConsoleRole } from "./console/ConsoleRole.js";
import { loadOrCreateSecrets } from "./credentials.js";
import { startDevicesRole } from "./devices/DevicesRole.js";
import { createLogger } from "./logger.js";
import { MqttBus } from "./mqtt/MqttBus.js";
import { Traffic } from "./mqtt/Traffic.js";
import { VirtualRobotAdapter } from "./robot/VirtualRobotAdapter.js";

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
}

export interface System {
  config: Config;
  clock: Clock;
  /** http://127.0.0.1:PORT of the console, when this process runs it */
  url: string;
  ports: { http: number; mqtt: number; sim: number; hueMock: number | null };
  /** messages on their way between this process's components (tests move virtual time only at 0) */
  traffic: Traffic;
  sim: SimRunner | null;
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
 * them, and starts them in dependency order (broker, sim, then the MQTT clients). `stop()` closes them in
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
  const ports: System["ports"] = { http: 0, mqtt: 0, sim: config.simPort, hueMock: null };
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

    const sceneFile = path.resolve(ROOT, config.scene);
    const { scene, warnings } = await loadSceneFileWithWarnings(sceneFile);
    for (const warning of warnings) log.warn({ component: "sim", scene: sceneFile }, warning);
    const robotId = config.robotId;

    const nonce = randomBytes(3).toString("hex");
    let broker: MqttBroker | null = null;
    if (has("broker") && !config.mqttUrl) {
      broker = new MqttBroker({
        host: config.mqttHost,
        port: config.mqttPort,
        logger: log.child({ component: "broker" }),
        credentials: [
          ...(single ? [single] : []),
          ...SERVICE_ROLES.map((role) => ({ ...secrets.services[role], publish: SERVICE_PUBLISH[role] })),
          toolsAccount,
        ],
        traffic: { traffic, tracked: (id) => id.endsWith(`-${nonce}`) },
      });
      ports.mqtt = await broker.start();
      running.push({ name: "broker", stop: () => broker?.stop() });
    }
    const mqttUrl = config.mqttUrl ?? `mqtt://127.0.0.1:${ports.mqtt || config.mqttPort}`;
    const connect = async (component: string, role: ServiceRole | null) => {
      const account = accountOf(role);
      const b = new MqttBus({
        url: mqttUrl,
        clientId: `ddr-${component}-${nonce}`,
        username: account.username,
        password: account.password,
        logger: log.child({ component, part: "mqtt" }),
        traffic,
      });
      await b.start();
      running.push({ name: `${component}-mqtt`, stop: () => b.stop() });
      return b;
    };
    // this process's components: each on its role's account
    const bus = (component: string) => connect(component, roleOfComponent(component));
    const connectBus = (component: string, as?: ServiceRole) => connect(component, as ?? null);

    let sim: SimRunner | null = null;
    if (has("sim")) {
      const simBus = await bus("sim");
      const viewer = new SimViewerPublisher(robotId, scene, simBus);
      const runner = new SimRunner({
        world: new World(scene),
        clock,
        ...(options.simTickMs !== undefined ? { tickMs: options.simTickMs } : {}),
      });
      sim = runner;
      runner.onSnapshot((s) => viewer.publishSnapshot(s));
      const server = new SimTcpServer({
        runner,
        host: config.simHost,
        port: config.simPort,
        logger: log.child({ component: "sim" }),
        onFrame: (direction) => (direction === "in" ? traffic.simIn++ : traffic.simOut++),
      });
      runner.start();
      running.push({ name: "sim-runner", stop: () => runner.stop() });
      ports.sim = await server.start();
      running.push({ name: "sim-tcp", stop: () => server.stop() });
      viewer.publishScene();
      viewer.publishSnapshot(runner.world.snapshot());
    }

    if (has("devices")) {
      const devices = await startDevicesRole({
        config,
        bus: await bus("devices"),
        clock,
        logger: log,
        realTimeOfDayMs: realTimeOfDayMs(),
        traffic,
      });
      running.push(...devices.components);
      ports.hueMock = devices.hueMockPort;
    }

    if (has("cleaner")) {
      const cleanerBus = await bus("cleaner");
      const blinker = new Blinker({
        bus: cleanerBus,
        clock,
        logger: log.child({ component: "blinker" }),
        blinkMs: config.blinkMs,
        robotId,
        // R-BlinkHue with the virtual robot, R-BlinkLed (the robot's own LED) with a physical one
        lamp: config.robot === "physical" ? "robotLed" : "hueLamp",
      });
      await blinker.start();
      running.push({ name: "blinker", stop: () => blinker.stop() });
      const cleaner = new CleanerService({
        robotId,
        room: roomInfo(scene),
        settings: {
          maxTemperature: config.maxTemperature,
          window: { from: config.windowFrom, to: config.windowTo },
          startDistance: config.startDistance,
          sensorTimeoutMs: config.sensorTimeoutMs,
          strategy: config.strategy,
          useMap: config.useMap,
        },
        bus: cleanerBus,
        clock,
        logger: log.child({ component: "cleaner" }),
        maps: new MapStore(path.resolve(config.mapsDir), log.child({ component: "maps" })),
        lamp: config.robot === "physical" ? "robotLed" : "hueLamp",
        ...(options.cleanerTickMs !== undefined ? { tickMs: options.cleanerTickMs } : {}),
        ...(options.onCleanerStep ? { onStep: options.onCleanerStep } : {}),
      });
      traffic.addProbe(() => cleaner.pending);
      await cleaner.start();
      running.push({ name: "cleaner", stop: () => cleaner.stop() });
    }

    // A physical robot implements ddr/{robot}/move and ddr/{robot}/event itself (docs/physical-robot.md).
    if (has("robot") && config.robot === "virtual") {
      const robotBus = await bus("robot");
      const adapter = new VirtualRobotAdapter({
        robotId,
        host: config.simHost === "0.0.0.0" ? "127.0.0.1" : config.simHost,
        port: ports.sim,
        bus: robotBus,
        clock,
        logger: log.child({ component: "robot" }),
        traffic,
      });
      await adapter.start();
      running.push({ name: "robot", stop: () => adapter.stop() });
    }

    let url = "";
    if (has("console")) {
      const consoleLog = log.child({ component: "console" });
      const role = await startConsoleRole({
        dataDir: config.dataDir,
        host: config.host,
        port: config.port,
        robotId,
        adminPassword: config.adminPassword,
        announce: options.announce ?? ((l: string) => consoleLog.warn(l)),
        idleMinutes: config.sessionIdleMinutes,
        trustProxy: config.trustProxy,
        sessionSecret: secrets.sessionSecret,
        bus: await bus("console"),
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
        health: (directory) => ({
          roles: config.roles,
          robots: directory.list().map((s) => ({ robot: s.robot, phase: s.phase })),
        }),
      });
      running.push({ name: "console", stop: () => role.stop() });
      ports.http = role.port;
      url = role.url;
      consoleLog.info(
        { url: `http://localhost:${ports.http}`, robot: topics.state(robotId) },
        "console ready",
      );
    }

    return { config, clock, url, ports, traffic, sim, connectBus, stop };
  } catch (err) {
    await stop();
    throw err;
  }
}

/** The real local time of day, ms since midnight: the composition root is where the real world enters. */
function realTimeOfDayMs(): number {
  const d = new Date();
  return ((d.getHours() * 60 + d.getMinutes()) * 60 + d.getSeconds()) * 1000;
}

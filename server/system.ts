import http from "node:http";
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
import { CleanerService } from "./cleaner/CleanerService.js";
import { MapStore } from "./cleaner/MapStore.js";
import { loadConfig, type Config, type Role } from "./config.js";
import { createConsoleApp } from "./console/ConsoleApp.js";
import { LoginLimiter } from "./console/LoginLimiter.js";
import { RobotDirectory } from "./console/RobotDirectory.js";
import { UserStore } from "./console/UserStore.js";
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
  /** a new started MQTT connection with the services' account, closed by stop() (tools and tests) */
  connectBus(component: string): Promise<MqttBus>;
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
  const wallClock = new RealClock(1);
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
    const serviceAccount: Credential =
      config.mqttUsername && config.mqttPassword
        ? { username: config.mqttUsername, password: config.mqttPassword }
        : secrets.mqtt;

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
        credentials: [serviceAccount],
        traffic: { traffic, tracked: (id) => id.endsWith(`-${nonce}`) },
      });
      ports.mqtt = await broker.start();
      running.push({ name: "broker", stop: () => broker?.stop() });
    }
    const mqttUrl = config.mqttUrl ?? `mqtt://127.0.0.1:${ports.mqtt || config.mqttPort}`;
    const bus = async (component: string) => {
      const b = new MqttBus({
        url: mqttUrl,
        clientId: `ddr-${component}-${nonce}`,
        username: serviceAccount.username,
        password: serviceAccount.password,
        logger: log.child({ component, part: "mqtt" }),
        traffic,
      });
      await b.start();
      running.push({ name: `${component}-mqtt`, stop: () => b.stop() });
      return b;
    };

    let sim: SimRunner | null = null;
    if (has("sim")) {
      const simBus = await bus("sim");
      const viewer = new SimViewerPublisher(robotId, scene, simBus);
      const runner = new SimRunner({ world: new World(scene), clock });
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
      const users = new UserStore(config.dataDir);
      await users.load();
      const created = await users.ensureAdmin(config.adminPassword);
      if (created?.generated) {
        const line = `first start: created user admin with password ${created.password} (shown once; change it later)`;
        (options.announce ?? ((l: string) => consoleLog.warn(l)))(line);
      }
      const consoleBus = await bus("console");
      const directory = new RobotDirectory(consoleBus, wallClock, consoleLog);
      await directory.start();
      const { app, identifyUpgrade } = createConsoleApp({
        users,
        directory,
        bus: consoleBus,
        limiter: new LoginLimiter({ clock: wallClock }),
        logger: consoleLog,
        sessionSecret: secrets.sessionSecret,
        clientDir: path.join(ROOT, "client", "dist"),
        health: () => ({
          roles: config.roles,
          robots: directory.list().map((s) => ({ robot: s.robot, phase: s.phase })),
        }),
        onLogout: (sessionId) => broker?.closeSession(sessionId),
      });
      const server = http.createServer(app);
      if (broker) broker.attachWebSocket(server, "/mqtt", identifyUpgrade);
      await new Promise<void>((resolve, reject) => {
        server.once("error", reject);
        server.listen(config.port, config.host, () => resolve());
      });
      ports.http = (server.address() as import("node:net").AddressInfo).port;
      url = `http://127.0.0.1:${ports.http}`;
      running.push({
        name: "http",
        stop: () =>
          new Promise<void>((resolve) => {
            server.closeAllConnections();
            server.close(() => resolve());
          }),
      });
      consoleLog.info(
        { url: `http://localhost:${ports.http}`, robot: topics.state(robotId) },
        "console ready",
      );
    }

    return { config, clock, url, ports, traffic, sim, connectBus: bus, stop };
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

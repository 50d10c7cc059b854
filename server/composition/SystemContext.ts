import { randomBytes } from "node:crypto";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { RealClock, type Clock } from "../../shared/clock.js";
import type { Logger } from "../../shared/logger.js";
import type { Scene } from "../../shared/scene.js";
import { loadSceneFileWithWarnings } from "../../sim/sceneLoader.js";
import { RoomLibrary } from "../rooms/RoomLibrary.js";
import type { SimRunner } from "../../sim/SimRunner.js";
import type { Credential, MqttBroker } from "../broker/MqttBroker.js";
import {
  SERVICE_PUBLISH,
  SERVICE_ROLES,
  SERVICE_SUBSCRIBE,
  type ServiceRole,
} from "../broker/serviceAccounts.js";
import type { CleanerServiceOptions } from "../cleaner/CleanerService.js";
import type { Config } from "../config.js";
import type { ConsoleRoleOptions } from "../console/ConsoleRole.js";
import type { ScryptCost } from "../console/passwords.js";
import { loadOrCreateSecrets } from "../credentials.js";
import { haRights } from "../homeassistant/haRights.js";
import type { Presence } from "../fleet/Presence.js";
import { createLogger } from "../logger.js";
import { MqttBus } from "../mqtt/MqttBus.js";
import { loadTlsFiles } from "../mqtt/tlsFiles.js";
import { InFlightCounter } from "../InFlightCounter.js";

/** The repository's root: scenes and the client's build are found from here. */
export const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..", "..");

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
  /**
   * false: the sims publish the scene and their first snapshot but not one per tick: for a process that runs
   * no console (npm run simulate), where no browser can subscribe to them; default true
   */
  simSnapshots?: boolean;
  /** told how long each cleaner session step took (npm run simulate's planner timings) */
  onCleanerStep?: CleanerServiceOptions["onStep"];
  /** told every state a cleaner publishes, in order (npm run simulate watches the run with it) */
  onCleanerState?: CleanerServiceOptions["onState"];
  /** the console's scrypt cost for new password hashes; default the strong STRONG_SCRYPT (tests: cheap) */
  passwordCost?: ScryptCost;
  /** wraps the console's login password check (tests hold hashes to control how many run at once) */
  wrapLoginCheck?: ConsoleRoleOptions["wrapLoginCheck"];
}

/** One robot of ROBOTS: its id, its place in the list (its sim port is SIM_PORT + index) and its room. */
export interface FleetRobot {
  robot: string;
  index: number;
  scene: Scene;
}

/** What this process listens on, filled in by the components as they start. */
export interface SystemPorts {
  http: number;
  mqtt: number;
  /** the first robot's sim port */
  sim: number;
  /** every robot's sim port, of the sims that run here */
  sims: Record<string, number>;
  hueMock: number | null;
}

/** A started MQTT connection of one component; `close()` says the component is offline and disconnects. */
export interface Connection {
  bus: MqttBus;
  close(): Promise<void>;
}

/** What every component is built from: the config, the clocks, and what the components share. */
export interface SystemContext {
  readonly config: Config;
  readonly clock: Clock;
  readonly wallClock: Clock;
  readonly log: Logger;
  readonly options: SystemOptions;
  /** messages on their way between this process's components (tests move virtual time only at 0) */
  readonly inFlight: InFlightCounter;
  readonly fleet: readonly FleetRobot[];
  /** the rooms: the built-in ones and the admins' (DATA_DIR/rooms), and which room each robot runs */
  readonly rooms: RoomLibrary;
  readonly ports: SystemPorts;
  /** every robot's sim that runs here, by robot id (the sim components keep it current) */
  readonly sims: Map<string, SimRunner>;
  /** the embedded broker while it runs (the console serves the browsers' MQTT from it) */
  broker: MqttBroker | null;
  /** what the embedded broker accepts, and which client ids are this process's (counted in `inFlight`) */
  readonly mqtt: { accounts: Credential[]; ownClient: (clientId: string) => boolean };
  /** signs the console's session cookies */
  readonly sessionSecret: string;
  /**
   * A started MQTT connection for `component`: with a role, that role's account (and its publish rights);
   * null, an account of this process only (any topic; never written to disk). `presence` is its will.
   */
  connect(component: string, role: ServiceRole | null, presence?: Presence): Promise<Connection>;
}

/**
 * The shared part of a system: secrets, MQTT accounts and TLS, the fleet's scenes (each file loaded once).
 * It starts nothing, so a failure here leaves nothing to stop.
 */
export async function createSystemContext(config: Config, options: SystemOptions): Promise<SystemContext> {
  const log = options.logger ?? createLogger(config.logLevel);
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
  const nonce = randomBytes(3).toString("hex");
  const inFlight = new InFlightCounter();
  const ha = config.haDiscovery ? haRights(config.haDiscoveryPrefix) : null;
  // A robot's chosen room outlives a restart; SCENE, SCENES only choose the first boot's rooms.
  const rooms = new RoomLibrary(
    path.join(ROOT, "sim", "scenes"),
    path.resolve(config.dataDir),
    log.child({ component: "rooms" }),
  );
  await rooms.load();
  const ports: SystemPorts = { http: 0, mqtt: 0, sim: config.simPort, sims: {}, hueMock: null };
  const ctx: SystemContext = {
    config,
    clock: options.clock ?? new RealClock(config.simSpeed),
    wallClock: options.wallClock ?? new RealClock(1),
    log,
    options,
    inFlight,
    fleet: await loadFleet(config, log, rooms),
    rooms,
    ports,
    sims: new Map(),
    broker: null,
    mqtt: {
      accounts: [
        ...(single ? [single] : []),
        ...SERVICE_ROLES.map((role) => ({
          ...secrets.services[role],
          publish: [...SERVICE_PUBLISH[role], ...(role === "console" && ha ? ha.console.publish : [])],
          subscribe: [...SERVICE_SUBSCRIBE[role], ...(role === "console" && ha ? ha.console.subscribe : [])],
        })),
        // Home Assistant's own account: its command topic only (server/homeassistant/haRights.ts)
        ...(ha && config.haMqttUsername && config.haMqttPassword
          ? [{ username: config.haMqttUsername, password: config.haMqttPassword, ...ha.homeAssistant }]
          : []),
        toolsAccount,
      ],
      ownClient: (id) => id.endsWith(`-${nonce}`),
    },
    sessionSecret: secrets.sessionSecret,
    connect: async (component, role, presence) => {
      const account = accountOf(role);
      const bus = new MqttBus({
        url: config.mqttUrl ?? `mqtt://127.0.0.1:${ports.mqtt || config.mqttPort}`,
        clientId: `ddr-${component}-${nonce}`,
        username: account.username,
        password: account.password,
        logger: log.child({ component, part: "mqtt" }),
        inFlight,
        ...(presence ? { will: presence.will() } : {}),
        ...(tls ? { tls } : {}),
      });
      await bus.start();
      return {
        bus,
        close: async () => {
          presence?.offline(bus);
          await bus.stop();
        },
      };
    },
  };
  return ctx;
}

/** Each robot of ROBOTS with its room: the one an admin chose, else its scene (SCENES, loaded once per file). */
async function loadFleet(config: Config, log: Logger, rooms: RoomLibrary): Promise<FleetRobot[]> {
  const scenes = new Map<string, Scene>();
  const fleet: FleetRobot[] = [];
  for (const [index, robot] of config.robots.entries()) {
    const chosen = rooms.roomOf(robot);
    if (chosen) {
      fleet.push({ robot, index, scene: chosen });
      continue;
    }
    const file = path.resolve(ROOT, config.scenes[index] ?? config.scene);
    let scene = scenes.get(file);
    if (!scene) {
      const loaded = await loadSceneFileWithWarnings(file);
      for (const warning of loaded.warnings) log.warn({ component: "sim", scene: file }, warning);
      scene = loaded.scene;
      scenes.set(file, scene);
    }
    fleet.push({ robot, index, scene });
  }
  return fleet;
}

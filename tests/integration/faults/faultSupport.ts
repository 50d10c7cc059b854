import path from "node:path";
import mqtt, { type MqttClient } from "mqtt";
import type { Config } from "../../../server/config.js";
import { expect } from "vitest";
import { topicFilter } from "../../../shared/topicTable.js";
import { TEST_PASSWORD, type TestSystem } from "../../helpers/testSystem.js";
import type { MqttBus } from "../../../server/mqtt/MqttBus.js";
import { randomBytes } from "node:crypto";
import { MqttBroker } from "../../../server/broker/MqttBroker.js";
import { InFlightCounter } from "../../../server/InFlightCounter.js";
import { startSystem, type System } from "../../../server/system.js";
import { VirtualTimeDriver } from "../../../server/tools/VirtualTimeDriver.js";
import { RealClock, VirtualClock, type Clock } from "../../../shared/clock.js";
import { silentLogger } from "../../../shared/logger.js";
import { ApiClient } from "../../helpers/ApiClient.js";
import { CHEAP_SCRYPT } from "../../helpers/cheapScrypt.js";
import {
  type Ctrl,
  type HueMockLights,
  type LogEntry,
  type Move,
  type RobotEvent,
} from "../../../shared/messages.js";
import type { RobotState } from "../../../shared/state.js";
import { topics } from "../../../shared/topics.js";
import { eventually } from "../../helpers/eventually.js";
import { MqttLinkProxy } from "../../helpers/MqttLinkProxy.js";

/** What the fault tests watch on MQTT, in arrival order, from one extra connection (as a console is). */
/**
 * The config every fault test's system shares: random ports on loopback, its data and maps in `root`, the
 * test admin, 10:00 on the clock (inside the window), no logs. The test adds its roles, broker and scene.
 */
export function faultSystemConfig(root: string, config: Partial<Config>): Partial<Config> {
  return {
    port: 0,
    host: "127.0.0.1",
    simPort: 0,
    hueMockPort: 0,
    dataDir: path.join(root, "data"),
    mapsDir: path.join(root, "maps"),
    adminPassword: TEST_PASSWORD,
    clockStart: "10:00",
    logLevel: "silent",
    ...config,
  };
}

/**
 * Log in as the test admin, wait until the robot and the sensors are ready, START, and wait until the
 * cleaner cleans with the bridge's light on: where a fault test breaks something mid-run.
 */
export async function cleaningWithTheLampOn(sys: TestSystem, rec: FaultRecorder): Promise<void> {
  expect((await sys.api.login("admin", TEST_PASSWORD)).status).toBe(200);
  await sys.runUntil(() => rec.ready, { what: "the robot and the sensors ready" });
  expect((await sys.api.json("POST", "/api/robots/ddr/start")).status).toBe(202);
  await sys.runUntil(() => rec.state?.phase === "cleaning" && rec.bridgeLightOn === true, {
    what: "cleaning, the bridge's light on",
  });
}

export class FaultRecorder {
  readonly moves: Move[] = [];
  readonly events: RobotEvent[] = [];
  readonly states: RobotState[] = [];
  readonly logs: LogEntry[] = [];
  /** ctrlEvent(hueLamp, on|off) as the blinker sent them */
  readonly lampCtrl: Ctrl[] = [];
  /** the embedded mock Hue bridge's lights, as it last published them (what the bridge holds) */
  bridge: HueMockLights | null = null;
  /** every presence message: which component's connection said it is online (or not) */
  readonly presence: Array<{ topic: string; online: boolean }> = [];

  static async on(bus: MqttBus, robot = "ddr"): Promise<FaultRecorder> {
    const rec = new FaultRecorder();
    await bus.subscribe(topics.move(robot), (m) => rec.moves.push(m));
    await bus.subscribe(topics.event(robot), (e) => rec.events.push(e));
    await bus.subscribe(topics.state(robot), (s) => rec.states.push(s));
    await bus.subscribe(topics.log(robot), (l) => rec.logs.push(l));
    await bus.subscribe(topics.ctrl("hueLamp"), (c) => rec.lampCtrl.push(c));
    await bus.subscribe(topics.hueMockLights(), (l) => (rec.bridge = l));
    for (const filter of [topicFilter("presence"), topicFilter("housePresence")])
      await bus.subscribe(filter, (p, topic) => rec.presence.push({ topic, online: p.online }));
    return rec;
  }

  get state(): RobotState | null {
    return this.states.at(-1) ?? null;
  }

  /** whether the mock bridge's light 1 is on (null before the bridge said anything) */
  get bridgeLightOn(): boolean | null {
    return this.bridge?.lights.find((l) => l.id === "1")?.on ?? null;
  }

  /** the cleaner sees the robot connected at the start point, and both sensors */
  get ready(): boolean {
    const s = this.state;
    return (
      !!s?.robotConnected &&
      s.conditions.sonar1 !== null &&
      s.conditions.temperature !== null &&
      s.conditions.clock !== null
    );
  }

  /** the components that said `online: true` in presence messages from index `from` on */
  onlineSince(from: number): Set<string> {
    return new Set(this.presence.slice(from).flatMap((p) => (p.online ? [p.topic] : [])));
  }

  connections(): boolean[] {
    return this.events.flatMap((e) => (e.type === "connection" ? [e.connected] : []));
  }
}

/**
 * how long after the witness has a message it counts as delivered everywhere (real time): generous, so a
 * busy machine delivering late never lets virtual time run ahead of a message (a false sensor timeout)
 */
const WITNESS_GRACE_MS = 50;

/**
 * Everything an external broker routes, heard by one client of the test's own subscribed to `#`. A broker
 * that counts nothing for the process (Mosquitto, unlike MqttBroker) has routed a publish once the witness
 * has it. The witness retries every 10 ms where the components retry every second (MqttBus), so after a
 * broker restart it has subscribed again before any component is back to publish.
 */
export class BrokerWitness {
  /** messages received since it first connected */
  heard = 0;
  /** subscribed to `#` on the current connection */
  subscribed = false;

  private constructor(private readonly client: MqttClient) {}

  static async connect(url: string, auth: { username?: string; password?: string }): Promise<BrokerWitness> {
    const client = mqtt.connect(url, {
      ...auth,
      clientId: `ddr-test-witness-${process.pid}`,
      protocolVersion: 4,
      reconnectPeriod: 10,
      resubscribe: false, // subscribed in "connect" below, at once
    });
    const witness = new BrokerWitness(client);
    // Mosquitto writes its copies to the other subscribers in the same turn of its loop as the witness's:
    // counted a moment later (real time), for a busy machine to read those sockets too. Nothing counts the
    // system's own deliveries, so this is the one approximation of the count.
    client.on("message", () => setTimeout(() => witness.heard++, WITNESS_GRACE_MS));
    client.on("close", () => (witness.subscribed = false));
    client.on("error", () => undefined); // refused while the broker is down: it retries
    client.on("connect", () => {
      client.subscribe("#", { qos: 1 }, (err) => (witness.subscribed = !err));
    });
    await eventually(() => witness.subscribed, `the witness subscribed on ${url}`);
    return witness;
  }

  /**
   * What VirtualTimeDriver reads for a system on an external broker: the system's own count (sim link,
   * queues) with its MQTT part made whole by the witness. A publish sent again because its PUBACK was lost
   * in a broker crash is heard twice, hence the floor at 0.
   */
  inFlight(counts: InFlightCounter): Pick<InFlightCounter, "count" | "activity"> {
    return {
      count: () => {
        const mqttPart = counts.published - counts.routed + (counts.delivered - counts.received);
        return counts.count() - mqttPart + Math.max(0, counts.published - this.heard);
      },
      activity: () => counts.activity() + this.heard,
    };
  }

  async stop(): Promise<void> {
    await this.client.endAsync(true);
  }
}

/** A whole system on an "external" broker the test owns (MqttBroker), on the virtual clock. */
export interface ExternalBrokerSystem {
  broker: MqttBroker;
  port: number;
  system: System;
  clock: VirtualClock;
  /** the console's and the cleaner's wall clock (see ExternalBrokerOptions.wallStart) */
  wallClock: Clock;
  driver: VirtualTimeDriver;
  /** between the system and the broker, with ExternalBrokerOptions.proxy */
  proxy: MqttLinkProxy | null;
  /** watching MQTT since before the robot was ready */
  rec: FaultRecorder;
  /** the recorder's connection (this process's own account: any topic) */
  bus: MqttBus;
  /** logged in as the test admin */
  api: ApiClient;
}

export interface ExternalBrokerOptions {
  /** reach the broker through an MqttLinkProxy, which can stall or cut one client's link */
  proxy?: boolean;
  /**
   * the console's and the cleaner's wall clock: the virtual clock from this date (ms since the epoch), so the
   * console's wait for a reply and the age of a command move with it; default the real clock
   */
  wallStart?: number;
}

/**
 * The product's MqttBroker started as an external broker, and console, cleaner, robot, sim and devices on it
 * (room-4x4), with a VirtualTimeDriver that also waits for what the broker carries: the broker counts its
 * routing for every client (they are all this process's) into its own InFlightCounter. Resolves once the
 * robot and the sensors are ready, with the admin logged in.
 */
export async function startOnExternalBroker(
  root: string,
  options: ExternalBrokerOptions = {},
): Promise<ExternalBrokerSystem> {
  const account = { username: "ddr-fault-test", password: randomBytes(18).toString("base64url") };
  const routing = new InFlightCounter();
  const broker = new MqttBroker({
    host: "127.0.0.1",
    port: 0,
    logger: silentLogger,
    credentials: [account],
    inFlight: { counter: routing, tracked: () => true },
  });
  const port = await broker.start();
  const proxy = options.proxy ? await MqttLinkProxy.start(port) : null;
  const clock = new VirtualClock(0);
  const { wallStart } = options;
  const wallClock: Clock =
    wallStart === undefined
      ? new RealClock(1)
      : {
          now: () => wallStart + clock.now(),
          timeout: (ms, fn) => clock.timeout(ms, fn),
          interval: (ms, fn) => clock.interval(ms, fn),
        };
  const system = await startSystem(
    faultSystemConfig(root, {
      roles: ["console", "cleaner", "robot", "sim", "devices"],
      mqttUrl: `mqtt://127.0.0.1:${proxy?.port ?? port}`,
      mqttUsername: account.username,
      mqttPassword: account.password,
      scene: "tests/requirements/scenes/room-4x4.json",
      blinkMs: 2000,
    }),
    { clock, wallClock, simTickMs: 250, passwordCost: CHEAP_SCRYPT },
  );
  const counts = system.inFlight;
  const onTheWay = () => {
    const count = counts.count() - routing.routed + routing.delivered;
    if (!proxy) return count;
    // what the proxy holds back or dropped is on no way anywhere; a dropped publish that its client sends
    // again is routed once more, hence the floor
    const { toBroker, toClient } = proxy.droppedPublishes;
    return Math.max(0, count - proxy.heldPublishes - toBroker - toClient);
  };
  const driver = new VirtualTimeDriver({
    clock,
    inFlight: {
      count: onTheWay,
      activity: () => counts.activity() + routing.routed + routing.delivered,
    },
  });
  const bus = await system.connectBus("recorder");
  const rec = await FaultRecorder.on(bus);
  const api = new ApiClient(system.url);
  expect((await api.login("admin", TEST_PASSWORD)).status).toBe(200);
  await driver.runUntil(() => rec.ready, { what: "the robot and the sensors ready" });
  return { broker, port, system, clock, wallClock, driver, proxy, rec, bus, api };
}

import { mkdtemp, rm } from "node:fs/promises";
import os from "node:os";
import path from "node:path";
import { RoomLibrary } from "../../server/rooms/RoomLibrary.js";
import { fileURLToPath } from "node:url";
import { afterEach, describe, expect, it } from "vitest";
import { MqttBroker } from "../../server/broker/MqttBroker.js";
import {
  SERVICE_PUBLISH,
  SERVICE_ROLES,
  SERVICE_SUBSCRIBE,
  type ServiceRole,
} from "../../server/broker/serviceAccounts.js";
import { loadConfig } from "../../server/config.js";
import type { Presence } from "../../server/fleet/Presence.js";
import { buildComponents } from "../../server/composition/ComponentList.js";
import { Composition } from "../../server/composition/Composition.js";
import type { SystemContext } from "../../server/composition/SystemContext.js";
import { MqttBus } from "../../server/mqtt/MqttBus.js";
import { PhysicalRobotEmulator } from "../../server/robot/PhysicalRobotEmulator.js";
import { InFlightCounter } from "../../server/InFlightCounter.js";
import { VirtualTimeDriver } from "../../server/tools/VirtualTimeDriver.js";
import { VirtualClock } from "../../shared/clock.js";
import { silentLogger } from "../../shared/logger.js";
import type { RobotState } from "../../shared/state.js";
import { topicFilter } from "../../shared/topicTable.js";
import { topics } from "../../shared/topics.js";
import { loadSceneFile } from "../../sim/sceneLoader.js";
import { SYSTEM } from "../../server/system.js";
import { startTestSystem, TEST_PASSWORD } from "../helpers/testSystem.js";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../..");
const SCENES = {
  ddr: "tests/integration/scenes/fleet-hall-5x5.json",
  ddr2: "tests/integration/scenes/fleet-study-6x4.json",
} as const;
type Robot = keyof typeof SCENES;
const ROBOTS: Robot[] = ["ddr", "ddr2"];

/** What one MQTT connection was delivered: each message a handler of its got, by topic. */
interface Delivery {
  topic: string;
  payload: unknown;
}

/** A sonar reading or a ctrl message: the per-robot traffic this issue moved off the shared topics. */
const isSonarOrCtrl = (topic: string) => /^ddr\/(?:[^/]+\/)?(?:sensors\/sonar[12]|ctrl\/[^/]+)$/.test(topic);
const robotOf = (payload: unknown) => (payload as { robot?: string }).robot;

/**
 * A fleet of two robots built as the composition root builds it (server/system.ts SYSTEM: per robot a
 * sim on its TCP port, the adapter and resync, the cleaner and the blinker, each on its own connection
 * with its role's account and ACL) on a real broker, on virtual time. Every connection's deliveries are
 * recorded on its bus, so the test sees who hears what: the default robot's sonars and ctrl on the 2018
 * names, the other robot's on topics of its own, and no component delivered another robot's messages.
 */
describe("a fleet's sonars and ctrl travel on each robot's own topics", () => {
  const cleanups: Array<() => Promise<void> | void> = [];
  afterEach(async () => {
    for (const c of cleanups.reverse()) await c();
    cleanups.length = 0;
  });

  async function startFleet() {
    const root = await mkdtemp(path.join(os.tmpdir(), "ddr-fleet-topics-"));
    cleanups.push(() => rm(root, { recursive: true, force: true }));
    const clock = new VirtualClock(0);
    const inFlight = new InFlightCounter();
    const accounts = SERVICE_ROLES.map((role) => ({
      username: `svc-${role}`,
      password: `password-of-${role}-account`,
      publish: SERVICE_PUBLISH[role],
      subscribe: SERVICE_SUBSCRIBE[role],
    }));
    const tools = { username: "tools", password: "password-of-the-tools-account" };
    const broker = new MqttBroker({
      host: "127.0.0.1",
      port: 0,
      logger: silentLogger,
      credentials: [...accounts, tools],
      inFlight: { counter: inFlight, tracked: () => true },
    });
    const url = `mqtt://127.0.0.1:${await broker.start()}`;
    cleanups.push(() => broker.stop());

    const delivered = new Map<string, Delivery[]>();
    const buses: MqttBus[] = [];
    cleanups.push(async () => {
      for (const b of buses.reverse()) await b.stop();
    });
    const open = async (component: string, role: ServiceRole | null, presence?: Presence) => {
      const account = role ? accounts[SERVICE_ROLES.indexOf(role)] : tools;
      if (!account) throw new Error(`no account for ${role}`);
      const bus = new MqttBus({
        url,
        clientId: `ddr-${component}`,
        username: account.username,
        password: account.password,
        logger: silentLogger,
        inFlight,
        ...(presence ? { will: presence.will() } : {}),
      });
      await bus.start();
      buses.push(bus);
      // Every subscription of the component's, each delivery recorded before the component's handler runs.
      const log: Delivery[] = [];
      delivered.set(component, log);
      const subscribe = bus.subscribe.bind(bus);
      bus.subscribe = (filter, on) =>
        subscribe(filter, (value, topic) => {
          log.push({ topic, payload: value });
          on(value, topic);
        });
      return bus;
    };

    // Everything on the broker, from before the first component: what travelled, and on which topic.
    const all: Delivery[] = [];
    const probe = await open("probe", null);
    await probe.subscribeUntyped("#", (payload, topic) => all.push({ topic, payload }));
    const states = new Map<string, RobotState>();
    await probe.subscribe(topicFilter("state"), (s) => states.set(s.robot, s));

    const config = loadConfig(
      {},
      {
        roles: ["sim", "cleaner", "robot"],
        robots: ROBOTS,
        scenes: ROBOTS.map((r) => SCENES[r]),
        simPort: 0,
        dataDir: path.join(root, "data"),
        mapsDir: path.join(root, "maps"),
        blinkMs: 500,
        logLevel: "silent",
      },
    );
    expect(config.robotId).toBe("ddr"); // the default robot: the first of ROBOTS
    const ctx: SystemContext = {
      config,
      clock,
      wallClock: clock,
      log: silentLogger,
      options: { simTickMs: 250 },
      inFlight,
      rooms: new RoomLibrary(path.join(root, "none"), path.join(root, "data"), silentLogger),
      fleet: await Promise.all(
        ROBOTS.map(async (robot, index) => ({
          robot,
          index,
          scene: await loadSceneFile(path.join(ROOT, SCENES[robot])),
        })),
      ),
      ports: { http: 0, mqtt: 0, sim: 0, sims: {}, hueMock: null },
      sims: new Map(),
      broker: null,
      mqtt: { accounts: [], ownClient: () => true },
      sessionSecret: "unused: no console here",
      connect: async (component, role, presence) => {
        const bus = await open(component, role, presence);
        return {
          bus,
          close: async () => {
            presence?.offline(bus);
            await bus.stop();
          },
        };
      },
    };
    // the composition root's own list, for the roles above: per robot its sim, blinker, cleaner and adapter
    const running = new Composition(silentLogger);
    cleanups.push(() => running.stop());
    for (const component of buildComponents(SYSTEM, ctx)) await running.add(component);
    const stops: Array<() => Promise<void> | void> = [];
    cleanups.push(async () => {
      for (const s of stops.reverse()) await s();
    });

    // The house's thermometer and clock, once a second, on their house-wide topics.
    const devices = await open("devices", "devices");
    const sense = () => {
      const ts = Math.round(clock.now());
      devices.send(topics.sensor("thermometer"), { origin: "thermometer", value: 21.5, ts });
      devices.send(topics.sensor("clock"), { origin: "clock", value: "10:00:00", ts });
    };
    sense();
    const senseTimer = clock.interval(1000, sense);
    stops.push(() => senseTimer.cancel());

    const driver = new VirtualTimeDriver({ clock, inFlight });
    await driver.runUntil(
      () => ROBOTS.every((r) => states.get(r)?.robotConnected && states.get(r)?.conditions.sonar1 !== null),
      { what: "both robots connected and seen by their sonar1" },
    );
    const consoleBus = await open("console", "console");
    return { all, delivered, driver, states, consoleBus };
  }

  it("gives ddr2's cleaner, blinker and adapter none of ddr's, and keeps ddr's on the contract's names", async () => {
    const { all, delivered, driver, states, consoleBus } = await startFleet();
    for (const robot of ROBOTS)
      consoleBus.send(topics.cmd(robot), { cmd: "start", id: `start-${robot}`, user: "alice" });
    await driver.runUntil(
      () => ROBOTS.every((r) => (states.get(r)?.moves ?? 0) >= 6 && states.get(r)?.phase === "cleaning"),
      { what: "both robots cleaning, six moves each" },
    );
    await driver.runFor(2000); // a few blinks more

    // What travelled: the default robot's on the 2018 names, ddr2's under its id; payloads name their robot.
    const traffic = all.filter((d) => isSonarOrCtrl(d.topic));
    const topicsOf = (robot: Robot) =>
      new Set(traffic.filter((d) => robotOf(d.payload) === robot).map((d) => d.topic));
    const own = {
      ddr: ["ddr/ctrl/blinker", "ddr/ctrl/hueLamp", "ddr/sensors/sonar1", "ddr/sensors/sonar2"],
      ddr2: [
        "ddr/ddr2/ctrl/blinker",
        "ddr/ddr2/ctrl/hueLamp",
        "ddr/ddr2/sensors/sonar1",
        "ddr/ddr2/sensors/sonar2",
      ],
    };
    for (const robot of ROBOTS) {
      const used = [...topicsOf(robot)];
      expect(own[robot], robot).toEqual(expect.arrayContaining(used)); // its own topics only…
      // …and the ones every run uses (sonar2 fires only if the robot has passed the end-point's beam)
      expect(used, robot).toEqual(expect.arrayContaining(own[robot].filter((t) => !t.endsWith("sonar2"))));
    }
    expect(traffic.every((d) => robotOf(d.payload) === "ddr" || robotOf(d.payload) === "ddr2")).toBe(true);
    const ddrMessages = traffic.filter((d) => robotOf(d.payload) === "ddr").length;
    expect(ddrMessages).toBeGreaterThan(20); // sonars as it left the start, blinker on, many lamp blinks

    // Who heard them: every component only its own robot's, and ddr2's components none of ddr's.
    for (const robot of ROBOTS)
      for (const component of ["cleaner", "blinker", "robot"]) {
        const heard = (delivered.get(`${component}-${robot}`) ?? []).filter((d) => isSonarOrCtrl(d.topic));
        expect(heard.length, `${component}-${robot} hears its own robot's`).toBeGreaterThan(0);
        const foreign = heard.filter((d) => robotOf(d.payload) !== robot);
        expect(foreign, `${component}-${robot} was delivered another robot's`).toEqual([]);
      }
    const ddr2Cleaner = delivered.get("cleaner-ddr2") ?? [];
    expect(
      ddr2Cleaner.filter((d) => d.topic.startsWith("ddr/sensors/sonar") || d.topic.startsWith("ddr/ctrl/")),
    ).toEqual([]);
    // the lamp ctrl ddr2's cleaner mirrors in its state is its own blinker's, all of it and only it
    const ddr2Lamp = traffic.filter((d) => d.topic === "ddr/ddr2/ctrl/hueLamp").length;
    expect(ddr2Cleaner.filter((d) => d.topic === "ddr/ddr2/ctrl/hueLamp").length).toBe(ddr2Lamp - 1); // but the boot "off"
    // the house's thermometer and clock still reach both cleaners
    for (const robot of ROBOTS)
      expect(delivered.get(`cleaner-${robot}`)?.some((d) => d.topic === "ddr/sensors/thermometer")).toBe(
        true,
      );
  });

  it("drives a physical fleet robot's LED on its own ctrl topic, and the default robot's on ddr/ctrl/robotLed", async () => {
    const t = await startTestSystem(
      { robot: "physical", robots: ROBOTS, scenes: ROBOTS.map((r) => SCENES[r]), blinkMs: 500 },
      { simTickMs: 250 },
    );
    cleanups.push(() => t.stop());
    expect((await t.api.login("admin", TEST_PASSWORD)).status).toBe(200);
    const emulators = new Map<Robot, PhysicalRobotEmulator>();
    for (const robot of ROBOTS) {
      const emulator = new PhysicalRobotEmulator({
        robotId: robot,
        defaultRobot: "ddr",
        simHost: "127.0.0.1",
        simPort: t.system.ports.sims[robot] ?? 0,
        bus: await t.system.connectBus(`robot-emulator-${robot}`, "robot"), // the robot's account and ACL
        clock: t.clock,
        logger: silentLogger,
        inFlight: t.system.inFlight,
      });
      await emulator.start();
      cleanups.push(() => emulator.stop());
      emulators.set(robot, emulator);
    }
    await t.runUntil(
      () => ROBOTS.every((r) => t.latest(r).robotConnected && t.latest(r).conditions.sonar1 !== null),
      { what: "both physical robots connected, each seen by its room's sonar1" },
    );
    expect((await t.api.json("POST", "/api/robots/ddr2/start")).status).toBe(202);
    await t.runUntil(() => t.latest("ddr2").phase === "cleaning", { what: "ddr2 cleaning" });
    await t.runFor(3000);
    const ddr2Led = emulators.get("ddr2")?.ledHistory ?? [];
    expect(ddr2Led.length).toBeGreaterThanOrEqual(5); // on, off, … every BLINK_MS
    ddr2Led.forEach((change, i) => expect(change.on).toBe(i % 2 === 0));
    const ddrLed = emulators.get("ddr")?.ledHistory ?? [];
    expect(ddrLed.every((c) => !c.on)).toBe(true); // ddr's blinker said off at boot, and nothing since

    expect((await t.api.json("POST", "/api/robots/ddr/start")).status).toBe(202);
    await t.runUntil(() => t.latest("ddr").phase === "cleaning", { what: "ddr cleaning too" });
    await t.runFor(2000);
    expect(emulators.get("ddr")?.ledHistory.some((c) => c.on)).toBe(true);
  });
});

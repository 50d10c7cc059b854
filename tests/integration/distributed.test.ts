import { existsSync } from "node:fs";
import { mkdtemp, readFile, rm } from "node:fs/promises";
import os from "node:os";
import path from "node:path";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import type { HistoryReply, RobotListEntry } from "../../shared/api.js";
import type { Presence } from "../../shared/messages.js";
import type { RobotState } from "../../shared/state.js";
import { MqttBus } from "../../server/mqtt/MqttBus.js";
import { silentLogger } from "../../shared/logger.js";
import { topicFilter } from "../../shared/topicTable.js";
import { ApiClient } from "../helpers/ApiClient.js";
import { buildChild, type ChildBuild } from "../helpers/childBuild.js";
import { eventually } from "../helpers/eventually.js";
import {
  findExecutable,
  MOSQUITTO_MISSING,
  startMosquitto,
  type RunningMosquitto,
} from "../helpers/Mosquitto.js";
import { outputs, startRoleProcess, type RoleProcess } from "../helpers/RoleProcess.js";

const ADMIN_PASSWORD = "distributed-admin-1";
const SITE = { username: "ddr-site", password: "a-site-password-for-mosquitto" };
const SCENES = {
  ddr: "tests/integration/scenes/fleet-hall-5x5.json",
  ddr2: "tests/integration/scenes/fleet-study-6x4.json",
  ddr3: "tests/integration/scenes/fleet-kitchen-4x6.json",
} as const;
const ROOMS = { ddr: "fleet-hall-5x5", ddr2: "fleet-study-6x4", ddr3: "fleet-kitchen-4x6" } as const;
type Robot = keyof typeof SCENES;
const FLEET: Robot[] = ["ddr", "ddr2", "ddr3"];
/** Real time is what the children run on: generous limits, and the outcome is asserted, never a duration. */
const RUN_TIMEOUT_MS = 150_000;
/**
 * The children's clock runs this many times faster than real time. Nothing they are asked to do depends on
 * how fast a process gets the CPU: the move and sensor timeouts (clock ms) are raised far beyond any stall
 * of a busy machine, and the rooms have no moving obstacles (a static room cleans the same whatever the
 * timing: collisions and move ends come from the sim with its own elapsed times).
 */
const SIM_SPEED = 10;
/** clock ms: 100 s of real time at SIM_SPEED 10 */
const GENEROUS_TIMEOUT_MS = String(1_000_000);

/**
 * What the broker carries, heard by a client of the test's own: states and presence. `until` waits for a
 * condition, re-checked on every message, with a generous timeout.
 */
class BrokerWatch {
  readonly states = new Map<string, RobotState>();
  readonly presence = new Map<string, Presence>();
  private readonly waiters = new Set<() => void>();
  private bus: MqttBus | null = null;

  async start(mosquitto: RunningMosquitto): Promise<void> {
    const bus = new MqttBus({
      url: mosquitto.url,
      clientId: `test-watch-${process.pid}`,
      ...(mosquitto.authenticated ? SITE : {}),
      logger: silentLogger,
    });
    this.bus = bus;
    await bus.start();
    await bus.subscribe(topicFilter("state"), (s) => this.heard(() => this.states.set(s.robot, s)));
    await bus.subscribe(topicFilter("presence"), (p, topic) =>
      this.heard(() => this.presence.set(topic.split("/").slice(1).join("/"), p)),
    );
    await bus.subscribe(topicFilter("housePresence"), (p, topic) =>
      this.heard(() => this.presence.set(topic.split("/").slice(1).join("/"), p)),
    );
  }

  state(robot: string): RobotState | undefined {
    return this.states.get(robot);
  }

  /** `ddr2/presence/cleaner`, `presence/console` */
  online(key: string): boolean | undefined {
    return this.presence.get(key)?.online;
  }

  until(check: () => boolean, what: string, timeoutMs: number, processes: RoleProcess[]): Promise<void> {
    if (check()) return Promise.resolve();
    return new Promise((resolve, reject) => {
      const waiter = () => {
        if (!check()) return;
        clearTimeout(timer);
        this.waiters.delete(waiter);
        resolve();
      };
      const timer = setTimeout(() => {
        this.waiters.delete(waiter);
        reject(new Error(`no ${what} within ${timeoutMs} ms\n${outputs(processes)}`));
      }, timeoutMs);
      this.waiters.add(waiter);
    });
  }

  async stop(): Promise<void> {
    await this.bus?.stop();
  }

  private heard(record: () => void): void {
    record();
    for (const w of [...this.waiters]) w();
  }
}

/** Re-ask the console until `check` holds: it hears the broker on its own connection, a moment later. */
async function consoleSees<T>(ask: () => Promise<T>, check: (v: T) => boolean, what: string): Promise<T> {
  const deadline = performance.now() + 30_000;
  for (;;) {
    const value = await ask();
    if (check(value)) return value;
    if (performance.now() > deadline)
      throw new Error(`the console never showed ${what}: ${JSON.stringify(value)}`);
    await new Promise((resolve) => setTimeout(resolve, 100));
  }
}

/**
 * A deployment of three processes on one Mosquitto: the console with the devices, the cleaner, and the
 * robot adapter with the sim, each started as `npm start` would be, with its ROLES, for every robot of
 * FLEET.
 */
async function startDeployment(
  main: ChildBuild,
  mosquitto: RunningMosquitto,
  root: string,
  /** filled as they start, so that afterAll kills them even when a later one fails */
  processes: RoleProcess[],
): Promise<{ api: ApiClient; mapsDir: string }> {
  const mapsDir = path.join(root, "maps");
  const common = (name: string): Record<string, string> => ({
    MQTT_URL: mosquitto.url,
    ...(mosquitto.authenticated ? { MQTT_USERNAME: SITE.username, MQTT_PASSWORD: SITE.password } : {}),
    DATA_DIR: path.join(root, `data-${name}`),
    MAPS_DIR: mapsDir,
    ROBOTS: FLEET.join(","),
    SCENES: FLEET.map((r) => SCENES[r]).join(","),
    // Three real processes on the real clock, each on its own: the cleaner's move and sensor timeouts are
    // clock ms, and at their defaults (5 s, 0.5 s of real time at SIM_SPEED 10) a busy 2-core machine that
    // stalls one process stops a correct run with robot-lost or sensor-timeout.
    SIM_SPEED: String(SIM_SPEED),
    MOVE_TIMEOUT_MS: GENEROUS_TIMEOUT_MS,
    SENSOR_TIMEOUT_MS: GENEROUS_TIMEOUT_MS,
    // the lamp is not under test here: a slow blink saves the children thousands of messages
    BLINK_MS: "5000",
    SIM_PORT: "0",
    HUE_MOCK_PORT: "0",
    PORT: "0",
    HOST: "127.0.0.1",
    ADMIN_PASSWORD,
    CLOCK_START: "10:00",
    LOG_LEVEL: "warn",
  });
  const start = async (name: string, roles: string) => {
    const p = await startRoleProcess(main, name, { ...common(name), ROLES: roles });
    processes.push(p);
    return p;
  };
  // One after the other, as the presence asserted below needs: a console started after the robot process
  // does not show the robot's and the sim's presence (seen here; not this test's business to fix). The
  // robot side before the cleaner: the cleaner must learn that the robot is there (RobotResync).
  const consoleProcess = await start("console", "console,devices");
  await start("robot", "robot,sim");
  await start("cleaner", "cleaner");
  const api = new ApiClient(`http://127.0.0.1:${consoleProcess.ready.ports.http}`);
  expect((await api.login("admin", ADMIN_PASSWORD)).status).toBe(200);
  return { api, mapsDir };
}

const ready = (s: RobotState | undefined) =>
  !!s &&
  s.robotConnected &&
  s.conditions.sonar1 !== null &&
  s.conditions.temperature !== null &&
  s.conditions.clock !== null;

interface SavedMap {
  room: string;
  cells: string[];
}

/**
 * One deployment for the file (three processes serving three robots, on one Mosquitto): the first test
 * cleans all three rooms, the second kills the cleaner process after those runs and starts a new one.
 */
describe("roles split across processes on Mosquitto: console+devices, cleaner, robot+sim", () => {
  let root = "";
  let mosquitto: RunningMosquitto | undefined;
  const processes: RoleProcess[] = [];
  const watch = new BrokerWatch();
  let api: ApiClient;
  let mapsDir = "";
  let main: ChildBuild;
  const wait = (check: () => boolean, what: string, ms = 60_000) => watch.until(check, what, ms, processes);

  beforeAll(async () => {
    // Fails, never skips, without the broker: .ci/run installs it.
    if (!findExecutable("mosquitto")) throw new Error(MOSQUITTO_MISSING);
    root = await mkdtemp(path.join(os.tmpdir(), "ddr-distributed-"));
    main = await buildChild("server/main.ts");
    mosquitto = await startMosquitto({ users: [SITE] });
    await watch.start(mosquitto);
    ({ api, mapsDir } = await startDeployment(main, mosquitto, root, processes));
  }, 180_000);
  afterAll(async () => {
    await watch.stop();
    for (const p of processes.reverse()) await p.kill();
    await mosquitto?.stop();
    await main?.remove();
    if (root) await rm(root, { recursive: true, force: true });
  }, 60_000);

  it(
    "cleans three rooms at once to done, saves three maps and records the runs in the history",
    async () => {
      expect(Object.keys(processes.find((p) => p.name === "robot")?.ready.ports.sims ?? {})).toEqual(FLEET);
      await wait(() => FLEET.every((r) => ready(watch.state(r))), "every robot connected and at its start");
      // every component of every robot said it is online, on its own connection
      for (const r of FLEET)
        for (const c of ["cleaner", "blinker", "robot", "sim"])
          expect(watch.online(`${r}/presence/${c}`), `${r} ${c}`).toBe(true);
      expect(watch.online("presence/console")).toBe(true);
      expect(watch.online("presence/devices")).toBe(true);
      const listed = await api.json<RobotListEntry[]>("GET", "/api/robots");
      expect(listed.body.map((r) => [r.robot, r.room])).toEqual(FLEET.map((r) => [r, ROOMS[r]]));

      for (const r of FLEET) {
        const start = await api.json<{ accepted: boolean; reason?: string }>(
          "POST",
          `/api/robots/${r}/start`,
        );
        expect(start, `${r}: ${JSON.stringify(start.body)}`).toEqual({
          status: 202,
          body: { accepted: true },
        });
      }
      await wait(
        () => FLEET.every((r) => ["done", "stopped"].includes(watch.state(r)?.phase ?? "")),
        "the end of every run",
        RUN_TIMEOUT_MS,
      );
      const savedMap = async (r: Robot): Promise<SavedMap> => {
        const file = path.join(mapsDir, `${ROOMS[r]}.json`);
        // the state says done while the save may still be on its way to the disk (another process)
        await eventually(() => existsSync(file), `${r}'s map saved`);
        return JSON.parse(await readFile(file, "utf8")) as SavedMap;
      };
      for (const r of FLEET) {
        const s = watch.state(r);
        expect(s?.phase, `${r}: ${s?.message ?? ""}`).toBe("done");
        expect(s?.progress, r).toBe(1);
        expect((await savedMap(r)).room).toBe(ROOMS[r]);
      }
      // the map is what the cleaner learnt: nothing in the hall, the desk in the study
      expect((await savedMap("ddr")).cells).toEqual(["00000", "00000", "00000", "00000", "00000"]);
      expect((await savedMap("ddr2")).cells).toEqual(["000000", "00xx00", "000000", "000000"]);
      for (const r of FLEET) {
        const history = await consoleSees(
          () => api.json<HistoryReply>("GET", `/api/history?robot=${r}`),
          (h) => h.body.runs[0]?.outcome === "done",
          `${r}'s run done in its history`,
        );
        expect(history.body.runs[0]).toMatchObject({ robot: r, room: ROOMS[r], user: "admin" });
      }
    },
    RUN_TIMEOUT_MS + 120_000,
  );

  it("shows the cleaner offline when its process dies; a new cleaner comes back idle, knowing the robots", async () => {
    // (after the first test: its runs left each robot's retained state done)
    expect(FLEET.map((r) => watch.state(r)?.phase)).toEqual(["done", "done", "done"]);
    // kill -9 the cleaner: Mosquitto sends its wills, the console shows it offline.
    const cleaner = processes.find((p) => p.name === "cleaner");
    if (!cleaner) throw new Error("no cleaner process");
    await cleaner.kill();
    for (const r of FLEET) {
      await wait(() => watch.online(`${r}/presence/cleaner`) === false, `${r}'s cleaner's will`);
      // the blinker ran in the same process, on its own connection with its own will
      await wait(() => watch.online(`${r}/presence/blinker`) === false, `${r}'s blinker's will`);
      expect(watch.online(`${r}/presence/robot`), r).toBe(true);
    }
    const list = await consoleSees(
      () => api.json<RobotListEntry[]>("GET", "/api/robots"),
      (l) => l.body.length === FLEET.length && l.body.every((e) => e.presence.cleaner?.online === false),
      "every robot's cleaner offline",
    );
    for (const entry of list.body)
      expect(entry.presence, entry.robot).toMatchObject({ robot: { online: true }, sim: { online: true } });

    // A new cleaner process: online again, and told by the robot side that the robot is connected.
    processes.splice(processes.indexOf(cleaner), 1);
    processes.push(await startRoleProcess(main, "cleaner-2", cleaner.env));
    for (const r of FLEET) {
      await wait(() => watch.online(`${r}/presence/cleaner`) === true, `${r}'s new cleaner online`);
      // Its first state is idle (the old one's, retained, was done), and it learns the robot is there.
      await wait(
        () => watch.state(r)?.phase === "idle" && watch.state(r)?.robotConnected === true,
        `${r}: the new cleaner's state, knowing the robot`,
      );
    }
  }, 120_000);
});

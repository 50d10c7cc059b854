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
/** Real time is what the children run on: generous limits, and the outcome is asserted, never a duration. */
const RUN_TIMEOUT_MS = 150_000;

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
 * robot adapter with the sim, each started as `npm start` would be, with its ROLES.
 */
async function startDeployment(
  mosquitto: RunningMosquitto,
  root: string,
  robots: Robot[],
  /** filled as they start, so that afterAll kills them even when a later one fails */
  processes: RoleProcess[],
): Promise<{ api: ApiClient; mapsDir: string }> {
  const mapsDir = path.join(root, "maps");
  const common = (name: string): Record<string, string> => ({
    MQTT_URL: mosquitto.url,
    ...(mosquitto.authenticated ? { MQTT_USERNAME: SITE.username, MQTT_PASSWORD: SITE.password } : {}),
    DATA_DIR: path.join(root, `data-${name}`),
    MAPS_DIR: mapsDir,
    ROBOTS: robots.join(","),
    SCENES: robots.map((r) => SCENES[r]).join(","),
    // Three real processes on the real clock: at SIM_SPEED N the cleaner's 5 s move timeout is 5/N s of
    // wall time, and a busy 2-core machine stalls a process for longer than the 0.55 s that 10 left.
    SIM_SPEED: "2",
    SIM_PORT: "0",
    HUE_MOCK_PORT: "0",
    PORT: "0",
    HOST: "127.0.0.1",
    ADMIN_PASSWORD,
    CLOCK_START: "10:00",
    SENSOR_TIMEOUT_MS: "60000",
    LOG_LEVEL: "warn",
  });
  const start = async (name: string, roles: string) => {
    const p = await startRoleProcess(name, { ...common(name), ROLES: roles });
    processes.push(p);
    return p;
  };
  const consoleProcess = await start("console", "console,devices");
  // The robot side first, the cleaner last: the cleaner must learn that the robot is there (RobotResync).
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

/**
 * A Mosquitto, a temp folder and the processes of the tests of one describe block: started before them,
 * everything killed and removed after them, also when a test fails.
 */
function siteForTheseTests(label: string) {
  let root = "";
  let mosquitto: RunningMosquitto | undefined;
  const processes: RoleProcess[] = [];
  const watch = new BrokerWatch();
  beforeAll(async () => {
    root = await mkdtemp(path.join(os.tmpdir(), `ddr-${label}-`));
    mosquitto = await startMosquitto({ users: [SITE] });
    await watch.start(mosquitto);
  }, 60_000);
  afterAll(async () => {
    await watch.stop();
    for (const p of processes.reverse()) await p.kill();
    await mosquitto?.stop();
    if (root) await rm(root, { recursive: true, force: true });
  }, 60_000);
  return {
    get: () => {
      if (!mosquitto) throw new Error("no mosquitto");
      return { mosquitto, root, processes, watch };
    },
  };
}

describe("roles split across processes on Mosquitto", () => {
  beforeAll(() => {
    // Fails, never skips, without the broker: .ci/run installs it.
    if (!findExecutable("mosquitto")) throw new Error(MOSQUITTO_MISSING);
  });

  describe("console+devices, cleaner, robot+sim: three processes", () => {
    const site = siteForTheseTests("distributed");

    it(
      "cleans a room to done with the map saved, and shows the cleaner offline when its process dies",
      async () => {
        const { mosquitto, root, processes, watch } = site.get();
        const { api, mapsDir } = await startDeployment(mosquitto, root, ["ddr"], processes);
        const wait = (check: () => boolean, what: string, ms = 60_000) =>
          watch.until(check, what, ms, processes);

        await wait(() => ready(watch.state("ddr")), "robot connected, at the start, devices reporting");
        for (const c of ["cleaner", "blinker", "robot", "sim"])
          expect(watch.online(`ddr/presence/${c}`), c).toBe(true);
        expect(watch.online("presence/console")).toBe(true);
        expect(watch.online("presence/devices")).toBe(true);

        const start = await api.json<{ accepted: boolean; reason?: string }>("POST", "/api/robots/ddr/start");
        expect(start, JSON.stringify(start.body)).toEqual({ status: 202, body: { accepted: true } });
        await wait(
          () => ["done", "stopped"].includes(watch.state("ddr")?.phase ?? ""),
          "the end of the run",
          RUN_TIMEOUT_MS,
        );
        const done = watch.state("ddr");
        expect(done?.phase, done?.message ?? "").toBe("done");
        expect(done?.progress).toBe(1);

        const map = JSON.parse(await readFile(path.join(mapsDir, `${ROOMS.ddr}.json`), "utf8")) as {
          room: string;
          cells: string[];
        };
        expect(map).toMatchObject({ room: ROOMS.ddr, cells: ["00000", "00000", "00000", "00000", "00000"] });
        const history = await consoleSees(
          () => api.json<HistoryReply>("GET", "/api/history?robot=ddr"),
          (h) => h.body.runs[0]?.outcome === "done",
          "the run done in its history",
        );
        expect(history.body.runs[0]).toMatchObject({ robot: "ddr", room: ROOMS.ddr, user: "admin" });

        // kill -9 the cleaner: Mosquitto sends its will, the console shows it offline.
        const cleaner = processes.find((p) => p.name === "cleaner");
        await cleaner?.kill();
        await wait(() => watch.online("ddr/presence/cleaner") === false, "the cleaner's will");
        // the blinker ran in the same process, on its own connection with its own will
        await wait(() => watch.online("ddr/presence/blinker") === false, "the blinker's will");
        expect(watch.online("ddr/presence/robot")).toBe(true);
        const list = await consoleSees(
          () => api.json<RobotListEntry[]>("GET", "/api/robots"),
          (r) => r.body[0]?.presence.cleaner?.online === false,
          "cleaner offline",
        );
        expect(list.body[0]?.presence).toMatchObject({ robot: { online: true }, sim: { online: true } });

        // A new cleaner process: online again, and told by the robot side that the robot is connected.
        if (!cleaner) throw new Error("no cleaner process");
        processes.splice(processes.indexOf(cleaner), 1);
        const again = await startRoleProcess("cleaner-2", cleaner.env);
        processes.push(again);
        await wait(() => watch.online("ddr/presence/cleaner") === true, "the new cleaner online");
        // Its first state is idle (the old one's, retained, was done), and it learns the robot is there.
        await wait(
          () => watch.state("ddr")?.phase === "idle" && watch.state("ddr")?.robotConnected === true,
          "the new cleaner's state, knowing the robot",
        );
      },
      RUN_TIMEOUT_MS + 120_000,
    );
  });

  describe("a fleet of three robots across the same three processes", () => {
    const site = siteForTheseTests("fleet");
    const fleet: Robot[] = ["ddr", "ddr2", "ddr3"];

    it(
      "cleans three rooms at once to done and saves three maps",
      async () => {
        const { mosquitto, root, processes, watch } = site.get();
        const { api, mapsDir } = await startDeployment(mosquitto, root, fleet, processes);
        const wait = (check: () => boolean, what: string, ms = 60_000) =>
          watch.until(check, what, ms, processes);
        expect(Object.keys(processes.find((p) => p.name === "robot")?.ready.ports.sims ?? {})).toEqual(fleet);

        await wait(() => fleet.every((r) => ready(watch.state(r))), "every robot connected and at its start");
        const listed = await api.json<RobotListEntry[]>("GET", "/api/robots");
        expect(listed.body.map((r) => [r.robot, r.room])).toEqual(fleet.map((r) => [r, ROOMS[r]]));

        for (const r of fleet) {
          const start = await api.json<{ accepted: boolean }>("POST", `/api/robots/${r}/start`);
          expect(start.status, `${r}: ${JSON.stringify(start.body)}`).toBe(202);
        }
        await wait(
          () => fleet.every((r) => ["done", "stopped"].includes(watch.state(r)?.phase ?? "")),
          "the end of every run",
          RUN_TIMEOUT_MS,
        );
        for (const r of fleet) {
          const s = watch.state(r);
          expect(s?.phase, `${r}: ${s?.message ?? ""}`).toBe("done");
          const map = JSON.parse(await readFile(path.join(mapsDir, `${ROOMS[r]}.json`), "utf8")) as {
            room: string;
            cells: string[];
          };
          expect(map.room).toBe(ROOMS[r]);
        }
        expect(JSON.parse(await readFile(path.join(mapsDir, `${ROOMS.ddr2}.json`), "utf8"))).toMatchObject({
          cells: ["000000", "00xx00", "000000", "000000"],
        });
      },
      RUN_TIMEOUT_MS + 120_000,
    );
  });
});

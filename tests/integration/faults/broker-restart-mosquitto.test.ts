import { randomBytes } from "node:crypto";
import { existsSync } from "node:fs";
import { mkdtemp, rm } from "node:fs/promises";
import os from "node:os";
import path from "node:path";
import { afterEach, describe, expect, it } from "vitest";
import { startSystem, type System } from "../../../server/system.js";
import { VirtualTimeDriver } from "../../../server/tools/VirtualTimeDriver.js";
import { VirtualClock } from "../../../shared/clock.js";
import type { RobotState } from "../../../shared/state.js";
import { topics } from "../../../shared/topics.js";
import { ApiClient } from "../../helpers/ApiClient.js";
import {
  findExecutable,
  MOSQUITTO_MISSING,
  startMosquitto,
  type RunningMosquitto,
} from "../../helpers/Mosquitto.js";
import { TEST_PASSWORD } from "../../helpers/testSystem.js";
import { BrokerWitness, FaultRecorder, faultSystemConfig } from "./faultSupport.js";
import { CHEAP_SCRYPT } from "../../helpers/cheapScrypt.js";
import { eventually } from "../../helpers/eventually.js";

const COMPONENTS = [
  "ddr/ddr/presence/blinker",
  "ddr/ddr/presence/cleaner",
  "ddr/ddr/presence/robot",
  "ddr/ddr/presence/sim",
  "ddr/presence/console",
  "ddr/presence/devices",
];

/**
 * Issue 7, fault "the broker restarts", on a real Mosquitto (broker-restart.test.ts does it on the product's
 * own broker): the whole system but the broker runs in this process on Mosquitto without persistence,
 * which is killed (SIGKILL) and started again on the same port, so every session, subscription and retained
 * message is gone. Every component must reconnect, resubscribe and say again what it had retained; a START
 * after a restart cleans the room to `done` through a second restart mid-run, and the map is saved.
 */
describe("fault: Mosquitto restarts", () => {
  let system: System | undefined;
  let mosquitto: RunningMosquitto | undefined;
  let witness: BrokerWitness | undefined;
  let root: string | undefined;
  afterEach(async () => {
    await system?.stop();
    await witness?.stop();
    await mosquitto?.stop();
    if (root) await rm(root, { recursive: true, force: true });
    system = mosquitto = witness = root = undefined;
  });

  it("every component reconnects and resubscribes, retained state comes back, a START cleans to done", async () => {
    if (!findExecutable("mosquitto")) throw new Error(MOSQUITTO_MISSING);
    root = await mkdtemp(path.join(os.tmpdir(), "ddr-mosquitto-restart-"));
    const account = { username: "ddr-fault-test", password: randomBytes(18).toString("base64url") };
    mosquitto = await startMosquitto({ users: [account], noDelay: true });
    const { port, url } = mosquitto;
    const auth = mosquitto.authenticated ? account : {};
    // before the system: it hears every publish the system makes (Mosquitto counts nothing for us)
    witness = await BrokerWitness.connect(url, auth);
    const clock = new VirtualClock(0);
    system = await startSystem(
      faultSystemConfig(root, {
        roles: ["console", "cleaner", "robot", "sim", "devices"],
        mqttUrl: url,
        ...(mosquitto.authenticated
          ? { mqttUsername: account.username, mqttPassword: account.password }
          : {}),
        scene: "tests/requirements/scenes/room-4x4.json",
        blinkMs: 2000,
      }),
      { clock, simTickMs: 250, passwordCost: CHEAP_SCRYPT },
    );
    const sys = system;
    const heard = witness;
    const driver = new VirtualTimeDriver({ clock, inFlight: heard.inFlight(sys.inFlight) });
    const rec = await FaultRecorder.on(await sys.connectBus("recorder"));
    // the retained presences follow its SUBACKs, deliveries that nothing counts: waited for as events
    await eventually(() => rec.onlineSince(0).size === COMPONENTS.length, "the retained presences");
    const api = new ApiClient(sys.url);
    await driver.runUntil(() => rec.ready, { what: "the robot and the sensors ready" });

    const restart = async () => {
      await driver.settle(); // a quiet moment: nothing is on its way
      expect([...rec.onlineSince(0)].sort(), JSON.stringify(rec.presence)).toEqual(COMPONENTS);
      const presenceBefore = rec.presence.length;
      await mosquitto?.kill();
      mosquitto = await startMosquitto({ users: [account], noDelay: true, port });
      expect(mosquitto.url).toBe(url);
      // each component says it is online after resubscribing, on the same connection: then it hears again
      await eventually(
        () => rec.onlineSince(presenceBefore).size >= COMPONENTS.length,
        `${COMPONENTS.join(", ")} online again`,
      );
      await eventually(
        () => heard.heard >= sys.inFlight.published,
        () =>
          "the witness hearing every publish since the restart (it subscribed before any component " +
          `was back): ${heard.heard} of ${sys.inFlight.published}`,
      );
      await driver.settle();
    };
    const retainedState = async (): Promise<RobotState | undefined> => {
      const late = await sys.connectBus(`late-subscriber-${rec.presence.length}`);
      let state: RobotState | undefined;
      await late.subscribe(topics.state("ddr"), (s) => (state = s));
      // Mosquitto sends it after the SUBACK: an event to wait for; nothing else moves meanwhile
      await eventually(() => state !== undefined, "the retained state at a fresh subscriber", 5000);
      await late.stop();
      return state;
    };

    // 1. restart while idle: a client that subscribes afterwards still finds the retained state
    await restart();
    expect(await retainedState()).toMatchObject({ robot: "ddr", phase: "idle", robotConnected: true });

    // 2. a START after the restart: the console's command reaches the cleaner, its reply comes back
    expect((await api.login("admin", TEST_PASSWORD)).status).toBe(200);
    const start = await api.json("POST", "/api/robots/ddr/start");
    expect(start, JSON.stringify(start.body)).toEqual({ status: 202, body: { accepted: true } });
    await driver.runUntil(() => rec.state?.phase === "cleaning" && rec.moves.length >= 4, {
      what: "4 moves",
    });

    // 3. a restart mid-run: the run goes on (the link of every component comes back at a quiet moment)
    await restart();
    const movesAtRestart = rec.moves.length;
    await driver.runUntil(() => rec.state?.phase === "done" || rec.state?.phase === "stopped", {
      maxSimMs: 10 * 60_000,
      what: "the end of the run",
    });
    expect(rec.state, rec.state?.message ?? "").toMatchObject({ phase: "done", progress: 1 });
    expect(rec.moves.length).toBeGreaterThan(movesAtRestart);
    expect(existsSync(path.join(root, "maps", "room-4x4.json"))).toBe(true);
    expect(await retainedState()).toMatchObject({ robot: "ddr", phase: "done", progress: 1 });
    const history = await api.json<{ runs: Array<{ outcome: string }> }>("GET", "/api/history");
    expect(history.body.runs.map((r) => r.outcome)).toEqual(["done"]);
  }, 60_000);
});

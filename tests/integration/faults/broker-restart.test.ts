import { existsSync } from "node:fs";
import { mkdtemp, rm } from "node:fs/promises";
import os from "node:os";
import path from "node:path";
import { afterEach, describe, expect, it } from "vitest";
import { MqttBroker } from "../../../server/broker/MqttBroker.js";
import type { System } from "../../../server/system.js";
import type { RuntimeSettings } from "../../../shared/settings.js";
import type { RobotState } from "../../../shared/state.js";
import { topics } from "../../../shared/topics.js";
import { startOnExternalBroker } from "./faultSupport.js";
import { eventually } from "../../helpers/eventually.js";

/**
 * Issue 7, fault "the broker restarts": the whole system (console, cleaner, robot, sim, devices) runs on an
 * "external" broker, the product's MqttBroker started by the test, which crashes and comes back on the same
 * port with nothing kept (no sessions, no subscriptions, no retained messages), as Mosquitto does without
 * persistence. Every component must reconnect and resubscribe (mqtt.js retries every second, real time;
 * the virtual clock waits), the retained messages must be published again by their owners (MqttBus), and
 * cleaning must work across it: a START after a restart cleans the room to `done`, through a second
 * restart mid-run, and the map is saved.
 */
describe("fault: the MQTT broker restarts", () => {
  let system: System | undefined;
  let broker: MqttBroker | undefined;
  let root: string | undefined;
  afterEach(async () => {
    await system?.stop();
    await broker?.stop();
    if (root) await rm(root, { recursive: true, force: true });
    system = broker = root = undefined;
  });

  it("every component reconnects and resubscribes, retained state comes back, a START cleans to done", async () => {
    root = await mkdtemp(path.join(os.tmpdir(), "ddr-broker-restart-"));
    const started = await startOnExternalBroker(root);
    ({ broker, system } = started);
    const { port, driver, rec, api } = started;
    const sys = system;
    const settings = (await api.json<RuntimeSettings>("GET", "/api/settings")).body;
    const changed = { ...settings, maxTemperature: 26.5 };
    expect((await api.json("PUT", "/api/settings", changed)).status).toBe(200);
    await driver.settle();

    const restart = async () => {
      await driver.settle(); // a quiet moment: nothing is on its way
      const clients = broker?.clientCount() ?? 0;
      const components = rec.onlineSince(0);
      expect([...components].sort()).toEqual([
        "ddr/ddr/presence/blinker",
        "ddr/ddr/presence/cleaner",
        "ddr/ddr/presence/robot",
        "ddr/ddr/presence/sim",
        "ddr/presence/console",
        "ddr/presence/devices",
      ]);
      const presenceBefore = rec.presence.length;
      expect(await broker?.restart()).toBe(port);
      expect(broker?.clientCount()).toBe(0);
      await eventually(() => (broker?.clientCount() ?? 0) >= clients, `${clients} clients back`);
      // each component says it is online after resubscribing, on the same connection: then it hears again
      await eventually(
        () => rec.onlineSince(presenceBefore).size >= components.size,
        `${[...components].join(", ")} online again`,
      );
      await driver.settle();
    };

    // 1. restart while idle: a client that subscribes afterwards still finds the retained messages
    await restart();
    const late = await sys.connectBus("late-subscriber");
    const retained: { state?: RobotState; settings?: RuntimeSettings; scene?: string } = {};
    await late.subscribe(topics.state("ddr"), (s) => (retained.state = s));
    await late.subscribe(topics.settings("ddr"), (s) => (retained.settings = s));
    await late.subscribe(topics.scene("ddr"), (s) => (retained.scene = s.name));
    await driver.settle();
    expect(retained.state).toMatchObject({ robot: "ddr", phase: "idle", robotConnected: true });
    expect(retained.settings).toEqual(changed);
    expect(retained.scene).toBe("room-4x4");

    // 2. a START after the restart: the console's command reaches the cleaner, its reply comes back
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
    expect(rec.state?.conditions.maxTemperature).toBe(26.5);
    expect(existsSync(path.join(root, "maps", "room-4x4.json"))).toBe(true);
    const history = await api.json<{ runs: Array<{ outcome: string }> }>("GET", "/api/history");
    expect(history.body.runs.map((r) => r.outcome)).toEqual(["done"]);
  });
});

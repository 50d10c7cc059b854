import { spawn, type ChildProcess } from "node:child_process";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { MqttBroker } from "../../../server/broker/MqttBroker.js";
import { MqttBus } from "../../../server/mqtt/MqttBus.js";
import { VirtualClock } from "../../../shared/clock.js";
import { silentLogger } from "../../../shared/logger.js";
import type { RobotEvent } from "../../../shared/messages.js";
import { topics } from "../../../shared/topics.js";
import { loadSceneFile } from "../../../sim/sceneLoader.js";
import { SimRunner } from "../../../sim/SimRunner.js";
import { SimTcpServer } from "../../../sim/SimTcpServer.js";
import { World } from "../../../sim/World.js";
import { buildChild, type ChildBuild } from "../../helpers/childBuild.js";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../../..");
const account = { username: "svc", password: "a-long-service-password" };

/**
 * `npm run robot:emulate` as its own process: a broker and a sim here (the sim on virtual time), the emulator
 * as a child connecting to both, and this test speaking the physical-robot MQTT contract to it.
 */
describe("npm run robot:emulate", () => {
  let broker: MqttBroker;
  let runner: SimRunner;
  let sim: SimTcpServer;
  let bus: MqttBus;
  let cli: ChildBuild;
  let child: ChildProcess;
  let stdout = "";
  const clock = new VirtualClock(0);
  const events: RobotEvent[] = [];

  // At least a minute of real time (6000 polls of >= 10 ms): at load 25 the emulator took 15 s to start.
  const until = async (check: () => boolean, what: string, stepMs = 0) => {
    for (let i = 0; i < 6000; i++) {
      if (check()) return;
      if (stepMs) clock.advance(stepMs);
      await new Promise((r) => setTimeout(r, 10));
    }
    throw new Error(`${what} did not happen; emulator said: ${stdout}`);
  };

  beforeAll(async () => {
    cli = await buildChild("server/cli/robotEmulate.ts");
    broker = new MqttBroker({ host: "127.0.0.1", port: 0, logger: silentLogger, credentials: [account] });
    const mqttPort = await broker.start();
    runner = new SimRunner({
      world: new World(await loadSceneFile(path.join(ROOT, "sim/scenes/empty-8x8.json"))),
      clock,
    });
    runner.start();
    sim = new SimTcpServer({ runner, host: "127.0.0.1", port: 0, logger: silentLogger });
    const simPort = await sim.start();
    bus = new MqttBus({
      url: `mqtt://127.0.0.1:${mqttPort}`,
      clientId: "test",
      ...account,
      logger: silentLogger,
    });
    await bus.start();
    await bus.subscribe(topics.event("ddr"), (e) => events.push(e));
    child = spawn(process.execPath, [cli.entry, "--sim-port", String(simPort)], {
      cwd: ROOT,
      env: {
        ...process.env,
        MQTT_URL: `mqtt://127.0.0.1:${mqttPort}`,
        MQTT_USERNAME: account.username,
        MQTT_PASSWORD: account.password,
        SIM_HOST: "127.0.0.1",
        LOG_LEVEL: "silent",
      },
    });
    child.stdout?.on("data", (c: Buffer) => (stdout += c.toString()));
    child.stderr?.on("data", (c: Buffer) => (stdout += c.toString()));
  }, 90_000);

  afterAll(async () => {
    if (child.exitCode === null) child.kill("SIGKILL");
    await bus.stop();
    await sim.stop();
    runner.stop();
    await broker.stop();
    await cli?.remove();
  });

  it("connects to the broker as the robot and to the sim as its body, and says so", async () => {
    await until(() => stdout.includes("robot ddr emulated"), "the emulator's start line");
    await until(
      () => events.some((e) => e.type === "connection" && e.connected),
      "connection: true on ddr/ddr/event",
    );
  }, 90_000);

  it("takes ddr/{robot}/move and answers moveDone on ddr/{robot}/event", async () => {
    await bus.publish(topics.move("ddr"), { move: "w", ms: 500, seq: 7 });
    await until(() => events.some((e) => e.type === "moveDone" && e.seq === 7), "moveDone 7", 50);
    expect(runner.world.pose()).toMatchObject({ col: 0, row: 1 });
  }, 90_000);

  it("prints its LED from ctrlEvent(robotLed), and its summary and a goodbye when stopped", async () => {
    await bus.publish(topics.ctrl("robotLed"), { target: "robotLed", payload: "on" });
    await until(() => /LED on\n/.test(stdout), "LED on");
    await bus.publish(topics.ctrl("hueLamp"), { target: "hueLamp", payload: "off" }); // not its LED
    await bus.publish(topics.ctrl("robotLed"), { target: "robotLed", payload: "off" });
    await until(() => /LED off\n/.test(stdout), "LED off");
    const exited = new Promise<number | null>((resolve) => child.once("exit", resolve));
    child.kill("SIGTERM");
    expect(await exited).toBe(0);
    expect(stdout).toMatch(/LED: 2 changes, last off\n$/);
    await until(() => events.some((e) => e.type === "connection" && !e.connected), "connection: false");
  }, 90_000);

  it("refuses a --robot that is no robot id, or not one of the fleet's ROBOTS, with exit code 2", async () => {
    const run = (args: string[], env: Record<string, string>) =>
      new Promise<{ code: number | null; stderr: string }>((resolve) => {
        let stderr = "";
        const c = spawn(process.execPath, [cli.entry, ...args], {
          cwd: ROOT,
          env: { ...process.env, MQTT_USERNAME: "u", MQTT_PASSWORD: "p", LOG_LEVEL: "silent", ...env },
        });
        c.stderr?.on("data", (chunk: Buffer) => (stderr += chunk.toString()));
        c.once("close", (code) => resolve({ code, stderr }));
      });
    const outsider = await run(["--robot", "ddr3"], { ROBOTS: "ddr,ddr2" });
    expect(outsider).toEqual({
      code: 2,
      stderr: 'robot:emulate: --robot: "ddr3" is not one of ROBOTS (ddr, ddr2)\n',
    });
    const bad = await run(["--robot", "DDR/#"], {});
    expect(bad.code).toBe(2);
    expect(bad.stderr).toMatch(/--robot: "DDR\/#" must match/);
  }, 90_000);
});

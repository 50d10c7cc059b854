import path from "node:path";
import { fileURLToPath } from "node:url";
import { afterEach, describe, expect, it } from "vitest";
import { VirtualRobotAdapter } from "../../../server/robot/VirtualRobotAdapter.js";
import { silentLogger } from "../../../shared/logger.js";
import { loadSceneFile } from "../../../sim/sceneLoader.js";
import { SimRunner } from "../../../sim/SimRunner.js";
import { SimTcpServer } from "../../../sim/SimTcpServer.js";
import type { SimEvent } from "../../../sim/simTypes.js";
import { World } from "../../../sim/World.js";
import { RecordingLogger } from "../../helpers/RecordingLogger.js";
import { startTestSystem, type TestSystem } from "../../helpers/testSystem.js";
import { cleaningWithTheLampOn, FaultRecorder } from "./faultSupport.js";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../../..");
const SCENE = "sim/scenes/empty-8x8.json";

/**
 * Issue 7, fault "the adapter loses the sim": the system runs console, broker, cleaner and devices; the test
 * runs the robot side (sim + its TCP server + the product's VirtualRobotAdapter, wired as the composition
 * root wires them, on the same clock and InFlightCounter) so it can cut the TCP link and take the sim's
 * server away. The cleaner must stop the run with `robot-lost` within 1 s of clock time and the lamp go
 * off (the blinker's ctrl and the mock Hue bridge's light); the adapter must reconnect with backoff, send
 * the halt it could not deliver, and report the link up again (`connection` event, robot state).
 */
describe("fault: the robot adapter loses the sim", () => {
  let t: TestSystem | undefined;
  const closers: Array<() => Promise<void> | void> = [];
  afterEach(async () => {
    for (const close of closers.reverse()) await close();
    closers.length = 0;
    await t?.stop();
    t = undefined;
  });

  it("stops robot-lost within 1 s, lamp off, then reconnects with backoff and reports ready", async () => {
    t = await startTestSystem(
      { roles: ["broker", "console", "cleaner", "devices"], scene: SCENE, blinkMs: 2000 },
      { simTickMs: 250 },
    );
    const sys = t;
    const { inFlight } = sys.system;
    const scene = await loadSceneFile(path.join(ROOT, SCENE));
    const runner = new SimRunner({ world: new World(scene), clock: sys.clock, tickMs: 250 });
    const simEvents: SimEvent[] = [];
    runner.onEvent((e) => simEvents.push(e));
    const serve = (port: number) => {
      const server = new SimTcpServer({
        runner,
        port,
        logger: silentLogger,
        onFrame: (direction) => (direction === "in" ? inFlight.simIn++ : inFlight.simOut++),
      });
      closers.push(() => server.stop());
      return server;
    };
    runner.start();
    closers.push(() => runner.stop());
    let server = serve(0);
    const port = await server.start();
    const adapterLog = new RecordingLogger();
    const adapter = new VirtualRobotAdapter({
      robotId: "ddr",
      host: "127.0.0.1",
      port,
      bus: await sys.system.connectBus("robot", "robot"),
      clock: sys.clock,
      logger: adapterLog,
      inFlight,
    });
    await adapter.start();
    closers.push(() => adapter.stop());
    const rec = await FaultRecorder.on(await sys.system.connectBus("recorder"));
    await cleaningWithTheLampOn(sys, rec);
    await sys.runFor(1500);
    expect(rec.state?.phase).toBe("cleaning");

    // 1. the link drops mid-run
    const droppedAt = sys.clock.now();
    const movesBefore = rec.moves.length;
    const linkChanges = () => rec.connections().slice(connectionsBefore);
    const connectionsBefore = rec.connections().length;
    expect(server.dropClients()).toBe(1);
    await sys.runUntil(() => rec.state?.phase === "stopped", { maxSimMs: 1000, what: "the stop" });
    expect(rec.state).toMatchObject({ reason: "robot-lost", message: "the robot disconnected" });
    expect((rec.state?.endedAt ?? Infinity) - droppedAt).toBeLessThan(1000);
    expect(rec.moves.slice(movesBefore).map((m) => m.move)).toEqual(["h"]);
    // the lamp: the blinker said off, the Hue adapter switched the bridge's light off
    await sys.runUntil(() => rec.bridgeLightOn === false, { maxSimMs: 1000, what: "the bridge's light off" });
    expect(rec.lampCtrl.at(-1)?.payload).toBe("off");

    // 2. the adapter reconnects (the server still listens), halts the robot, says the link is up
    const simEventsBefore = simEvents.length;
    await sys.runUntil(() => rec.state?.robotConnected === true, { maxSimMs: 1000, what: "reconnected" });
    expect(linkChanges()).toEqual([false, true]);
    expect(simEvents.slice(simEventsBefore)).toContainEqual(
      expect.objectContaining({ type: "moveDone", kind: "halt" }),
    );
    const pose = runner.world.pose();
    await sys.runFor(2000);
    expect(runner.world.pose()).toEqual(pose);

    // 3. the sim goes away for longer: retries back off 250, 500, 1000 … ms up to 5 s
    await server.stop();
    const retries = () =>
      adapterLog.lines.filter((l) => l.msg.startsWith("sim not reachable")).map((l) => l.data.retryInMs);
    const retriesBefore = retries().length;
    await sys.runUntil(() => retries().length >= retriesBefore + 7, { maxSimMs: 30_000, what: "7 retries" });
    expect(rec.state?.robotConnected).toBe(false);
    expect(retries().slice(retriesBefore, retriesBefore + 7)).toEqual([
      250, 500, 1000, 2000, 4000, 5000, 5000,
    ]);
    expect(adapterLog.lines.filter((l) => l.msg.startsWith("sim not reachable")).at(-1)?.data.err).toMatch(
      /ECONNREFUSED/,
    );

    // 4. the sim is back on the same port: the adapter finds it at its next try and reports ready
    server = serve(port);
    expect(await server.start()).toBe(port);
    const back = sys.clock.now();
    await sys.runUntil(() => rec.state?.robotConnected === true, { maxSimMs: 6000, what: "back" });
    expect(sys.clock.now() - back).toBeLessThanOrEqual(5000);
    expect(linkChanges()).toEqual([false, true, false, true]);
    expect(rec.state?.phase).toBe("stopped");
  });
});

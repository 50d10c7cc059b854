import { mkdtemp, rm } from "node:fs/promises";
import net from "node:net";
import os from "node:os";
import path from "node:path";
import { afterEach, describe, expect, it } from "vitest";
import { SimComponent } from "../../server/composition/SimComponent.js";
import { startSystem, type System } from "../../server/system.js";
import { VirtualClock } from "../../shared/clock.js";
import { startTestSystem, TEST_PASSWORD, type TestSystem } from "../helpers/testSystem.js";

/** Whether something still listens on 127.0.0.1:port (a refused connection: nothing does). */
function listening(port: number): Promise<boolean> {
  return new Promise((resolve) => {
    const socket = net.connect(port, "127.0.0.1");
    socket.once("connect", () => {
      socket.destroy();
      resolve(true);
    });
    socket.once("error", () => resolve(false));
  });
}

/** A port nobody listens on (the OS's free one, closed again). */
async function freePort(): Promise<number> {
  const server = net.createServer();
  await new Promise<void>((resolve) => server.listen(0, "127.0.0.1", resolve));
  const { port } = server.address() as net.AddressInfo;
  await new Promise<void>((resolve) => server.close(() => resolve()));
  return port;
}

/**
 * The composition root (server/system.ts): one list of components, started in order, stopped in reverse,
 * replaceable while the system runs, and nothing left behind by a stop or by a boot that failed halfway.
 */
describe("the system's composition", () => {
  let t: TestSystem | undefined;
  afterEach(async () => {
    await t?.stop();
    t = undefined;
  });

  it("runs the list in order, and stop() leaves no timer and no listening socket behind", async () => {
    t = await startTestSystem();
    const { system, clock } = t;
    expect(system.components.names()).toEqual([
      "broker",
      "sim-ddr",
      "sim-recorder-ddr",
      "devices",
      "hue",
      "blinker-ddr",
      "cleaner-ddr",
      "robot-ddr",
      "console",
      "bus-test-1", // the test system's own watcher
    ]);
    const { http, mqtt, sims, hueMock } = system.ports;
    const ports = [http, mqtt, sims.ddr ?? 0, hueMock ?? 0];
    for (const port of ports) expect(await listening(port), `port ${port} before stop`).toBe(true);
    expect(clock.pending()).toBeGreaterThan(0);

    await system.stop();
    expect(system.components.names()).toEqual([]);
    expect(clock.pending()).toBe(0); // every component's timers are gone
    for (const port of ports) expect(await listening(port), `port ${port} after stop`).toBe(false);
    expect(system.sim).toBeNull();
  });

  it("replaces a robot's sim while the system runs: same port, the adapter links to the new one", async () => {
    t = await startTestSystem({}, { simTickMs: 250 });
    const { system } = t;
    const before = system.sim;
    const port = system.ports.sims.ddr;
    await t.runUntil(() => t?.latest().robotConnected === true, { what: "the robot linked" });
    const robot = system.context.fleet[0];
    if (!robot || !before) throw new Error("no robot ddr with its sim");

    await system.components.replace(new SimComponent(system.context, robot));
    const after = system.sim;
    expect(after).not.toBeNull();
    expect(after).not.toBe(before);
    expect(system.ports.sims.ddr).toBe(port);
    expect(system.components.names().indexOf("sim-ddr")).toBe(1); // its place in the stop order kept
    await t.runUntil(() => t?.latest().robotConnected === true && after?.world.isMoving() === false, {
      what: "the adapter linked to the new sim",
    });
    expect(await t.api.login("admin", TEST_PASSWORD)).toHaveProperty("status", 200);
    expect((await t.api.json("POST", "/api/robots/ddr/start")).status).toBe(202);
    await t.runUntil(() => (t?.latest().moves ?? 0) >= 3, {
      what: "three moves in the new sim",
    });
    expect(after?.world.visitedGrid().join("")).toMatch(/1/);
  });

  it("a boot that fails halfway stops what had started, and says why", async () => {
    const mqttPort = await freePort();
    const clock = new VirtualClock(0);
    const dataDir = await mkdtemp(path.join(os.tmpdir(), "ddr-composition-"));
    let system: System | undefined;
    try {
      // the broker starts, then the robot adapter cannot: its sim would be on a random port elsewhere
      const boot = startSystem(
        { roles: ["broker", "robot"], mqttPort, simPort: 0, logLevel: "silent", dataDir },
        { clock },
      ).then((s) => (system = s));
      await expect(boot).rejects.toThrow(/^SIM_PORT: 0 \(a random port\) works only when the sim runs/);
      expect(system).toBeUndefined();
      expect(await listening(mqttPort)).toBe(false); // the broker had started: it was stopped again
      expect(clock.pending()).toBe(0);
    } finally {
      await system?.stop();
      await rm(dataDir, { recursive: true, force: true });
    }
  });
});

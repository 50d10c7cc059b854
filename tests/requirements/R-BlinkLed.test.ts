import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { LED_HISTORY_SIZE, PhysicalRobotEmulator } from "../../server/robot/PhysicalRobotEmulator.js";
import { topics } from "../../shared/topics.js";
import { silentLogger } from "../../shared/logger.js";
import { startTestSystem, TEST_PASSWORD, type TestSystem } from "../helpers/testSystem.js";

const USER = "r-blinkled-whitelisted-user";

/**
 * R-BlinkLed: blink the robot's own LED while cleaning, when the robot is a physical one. The system runs with
 * ROBOT=physical (no virtual adapter: the robot speaks MQTT itself), and the robot is `robot:emulate`'s
 * emulator on top of the sim, which records its LED from ctrlEvent(robotLed, on|off).
 */
describe("R-BlinkLed", () => {
  let t: TestSystem;
  let robot: PhysicalRobotEmulator;

  beforeAll(async () => {
    t = await startTestSystem({ robot: "physical", hueUsername: USER, blinkMs: 500 });
    expect((await t.api.login("admin", TEST_PASSWORD)).status).toBe(200);
  });
  afterAll(async () => {
    await robot?.stop();
    await t?.stop();
  });

  it("has no robot until the physical one connects over MQTT", async () => {
    await t.runFor(2000);
    expect((await t.state()).robotConnected).toBe(false);
    const refused = await t.api.json<{ accepted: boolean; reason: string }>("POST", "/api/robots/ddr/start");
    expect(refused.status).toBe(409);
    robot = new PhysicalRobotEmulator({
      robotId: "ddr",
      simHost: "127.0.0.1",
      simPort: t.system.ports.sim,
      bus: await t.system.connectBus("robot-emulator", "robot"), // the robot's own account and ACL
      clock: t.clock,
      logger: silentLogger,
      inFlight: t.system.inFlight,
    });
    await robot.start();
    await t.runUntil(
      async () => (await t.state()).robotConnected && (await t.state()).conditions.sonar1 !== null,
      {
        what: "the physical robot connected, at the start point",
      },
    );
    expect(robot.led).toBeNull();
  });

  it("blinks the LED every BLINK_MS while cleaning, and not the Hue lamp", async () => {
    const start = await t.api.json<{ accepted: boolean }>("POST", "/api/robots/ddr/start");
    expect(start).toEqual({ status: 202, body: { accepted: true } });
    await t.runUntil(async () => (await t.state()).phase === "cleaning", { what: "phase cleaning" });
    const moves = (await t.state()).moves;
    await t.runFor(5000);
    expect((await t.state()).phase).toBe("cleaning");
    expect((await t.state()).moves).toBeGreaterThan(moves); // the emulated robot really drives
    const history = robot.ledHistory;
    expect(history.length).toBeGreaterThanOrEqual(10);
    history.forEach((change, i) => expect(change.on).toBe(i % 2 === 0)); // on, off, on, …
    for (let i = 1; i < history.length; i++)
      expect((history[i]?.at ?? 0) - (history[i - 1]?.at ?? 0)).toBe(500);
    const hue = await fetch(`http://127.0.0.1:${t.system.ports.hueMock ?? 0}/api/${USER}/lights/1`);
    expect(((await hue.json()) as { state: { on: boolean } }).state.on).toBe(false);
  });

  it("leaves the LED off after STOP", async () => {
    const stop = await t.api.json<{ accepted: boolean }>("POST", "/api/robots/ddr/stop");
    expect(stop.status).toBe(202);
    await t.runUntil(async () => (await t.state()).phase === "stopped", { what: "phase stopped" });
    await t.settle();
    expect(robot.led).toBe(false);
    const changes = robot.ledChanges;
    await t.runFor(3000);
    expect(robot.ledChanges).toBe(changes);
    expect(robot.led).toBe(false);
  });

  // The emulator runs for days as its own process (`npm run robot:emulate`); its LED history grew by every
  // change, two a second while cleaning.
  it("keeps the last LED_HISTORY_SIZE changes and counts them all", async () => {
    const bus = await t.system.connectBus("led-test"); // any topic: stands in for the blinker
    const before = robot.ledChanges;
    const n = LED_HISTORY_SIZE + 50;
    for (let i = 0; i < n; i++)
      await bus.publish(topics.robotCtrl("ddr", "ddr", "robotLed"), {
        target: "robotLed",
        payload: i % 2 === 0 ? "on" : "off",
      });
    await t.settle();
    expect(robot.ledChanges).toBe(before + n);
    expect(robot.ledHistory).toHaveLength(LED_HISTORY_SIZE);
    expect(robot.ledHistory.at(-1)?.on).toBe((n - 1) % 2 === 0);
    expect(robot.led).toBe((n - 1) % 2 === 0);
  });
});

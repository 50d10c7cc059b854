import type { MqttClient } from "mqtt";
import { afterAll, afterEach, beforeAll, describe, expect, it } from "vitest";
import { MqttBroker } from "../../../server/broker/MqttBroker.js";
import { RobotDirectory } from "../../../server/console/RobotDirectory.js";
import { createSession } from "../../../server/cleaner/session/Session.js";
import { toRobotState } from "../../../server/cleaner/session/toRobotState.js";
import { MqttBus } from "../../../server/mqtt/MqttBus.js";
import { VirtualClock } from "../../../shared/clock.js";
import { silentLogger } from "../../../shared/logger.js";
import type { Presence } from "../../../shared/messages.js";
import { rejectedInput } from "../../../shared/rejectedInput.js";
import type { RobotState } from "../../../shared/state.js";
import { eventually } from "../../helpers/eventually.js";
// a cleaner session's state, as a cleaner would publish it
import { ROOM } from "../../unit/server/cleaner/session/fixtures.js";
import { SETTINGS } from "../../unit/server/cleaner/session/scriptedRobot.js";
import { closed, connectMqtt, startConsoleSystem, type ConsoleSystem } from "./harness.js";

const unknownRobotRefusals = () => rejectedInput.snapshot().broker["unknown-robot"];

/**
 * Service credentials that leaked can publish on `ddr/+/…` of their role: without a check of the robot
 * level they could make robots up, and each made-up robot's retained state and presence would stay in the
 * broker's store and the console's lists for good. The system knows its robots (ROBOTS); the rest is refused.
 */
describe("robots that are not one of ROBOTS", () => {
  let t: ConsoleSystem;
  let tcpUrl: string;
  const clients: MqttClient[] = [];
  beforeAll(async () => {
    t = await startConsoleSystem();
    tcpUrl = `mqtt://127.0.0.1:${t.system.ports.mqtt}`;
  });
  afterAll(async () => {
    for (const c of clients) c.end(true);
    await t?.stop();
  });

  it("the broker refuses a leaked cleaner account's retained state for a made-up robot, and counts it", async () => {
    const api = await t.login();
    await eventually(async () => (await api.json("GET", "/api/robots/ddr")).status === 200, "ddr's state");
    const ddr = (await api.json<RobotState>("GET", "/api/robots/ddr")).body;
    const before = unknownRobotRefusals();
    const leaked = await connectMqtt(tcpUrl, { ...t.account("cleaner"), clientId: "leaked-cleaner" });
    clients.push(leaked);
    const gone = closed(leaked);
    const listed = async () =>
      (await api.json<RobotState[]>("GET", "/api/robots")).body.map((r) => r.robot).sort();
    leaked.publish("ddr/made-up/state", JSON.stringify({ ...ddr, robot: "made-up" }), {
      qos: 1,
      retain: true,
    });
    // before, the broker kept it retained and the console listed the made-up robot
    await eventually(
      async () => unknownRobotRefusals() > before || (await listed()).length > 1,
      "the publish refused, or listed",
    );
    expect(await listed()).toEqual(["ddr"]);
    expect(unknownRobotRefusals()).toBe(before + 1);
    await gone; // a refused publish closes the connection (MQTT 3.1.1 §3.3.5), as for any other topic

    // the robots it knows are untouched: the same account may still publish ddr's
    const cleaner = await connectMqtt(tcpUrl, { ...t.account("cleaner"), clientId: "leaked-cleaner-2" });
    clients.push(cleaner);
    await cleaner.publishAsync(
      "ddr/ddr/log",
      JSON.stringify({ ts: 1, level: "info", message: "still ddr" }),
      {
        qos: 1,
      },
    );
    expect(cleaner.connected).toBe(true);
  });

  it("refuses a subscription naming a made-up robot, and grants the same one of a known robot", async () => {
    const cleaner = await connectMqtt(tcpUrl, { ...t.account("cleaner"), clientId: "leaked-reader" });
    clients.push(cleaner);
    const before = unknownRobotRefusals();
    // SUBACK 0x80 (MQTT 3.1.1 §3.9.3); before, it was granted: the account's filter ddr/+/cmd covers any robot
    await expect(cleaner.subscribeAsync("ddr/made-up/cmd", { qos: 1 })).rejects.toThrow(/Subscribe error/);
    expect(unknownRobotRefusals()).toBe(before + 1);
    for (const filter of ["ddr/ddr/cmd", "ddr/+/cmd"])
      expect(
        (await cleaner.subscribeAsync(filter, { qos: 1 })).map((g) => g.qos),
        filter,
      ).toEqual([1]);
  });
});

/**
 * On an external broker (its ACL is not ours: Mosquitto, EMQX, or this one without `robots`), the console
 * itself keeps only the robots of ROBOTS: what it hears about others is dropped.
 */
describe("the console's robot directory on an external broker", () => {
  let broker: MqttBroker | undefined;
  const buses: MqttBus[] = [];
  afterEach(async () => {
    for (const b of buses.splice(0)) await b.stop();
    await broker?.stop();
    broker = undefined;
  });

  it("holds the state, presence and log of known robots only", async () => {
    const account = { username: "external", password: "external-broker-password" };
    broker = new MqttBroker({ host: "127.0.0.1", port: 0, logger: silentLogger, credentials: [account] });
    const url = `mqtt://127.0.0.1:${await broker.start()}`;
    const connect = async (clientId: string) => {
      const bus = new MqttBus({ url, clientId, logger: silentLogger, ...account });
      buses.push(bus);
      await bus.start();
      return bus;
    };
    const directory = new RobotDirectory(await connect("console"), new VirtualClock(0), silentLogger, [
      "ddr",
      "ddr2",
    ]);
    await directory.start();
    const anyone = await connect("anyone");
    const online = (component: "robot" | "cleaner"): Presence => ({ component, online: true, at: 1 });
    const log = { ts: 1, level: "info", message: "hello" } as const;
    for (const robot of ["made-up", "ddr2"]) {
      const state = toRobotState(createSession(ROOM, SETTINGS), robot, 1);
      await anyone.publishRaw(`ddr/${robot}/state`, JSON.stringify(state), { retain: true });
      await anyone.publishRaw(`ddr/${robot}/presence/robot`, JSON.stringify(online("robot")), {
        retain: true,
      });
      await anyone.publishRaw(`ddr/${robot}/log`, JSON.stringify(log));
    }
    // the last one, on the same connections: once it is in, the ones before it are too
    await eventually(() => directory.log("ddr2").length === 1, "ddr2's log line");
    expect(directory.presenceOf("ddr2")).toEqual({ robot: { online: true, at: 1 } });
    expect(directory.list().map((r) => r.robot)).toEqual(["ddr2"]);
    // before, the made-up robot had its state, presence and log kept like ddr2's
    expect(directory.get("made-up")).toBeUndefined();
    expect(directory.presenceOf("made-up")).toEqual({});
    expect(directory.log("made-up")).toEqual([]);
  });
});

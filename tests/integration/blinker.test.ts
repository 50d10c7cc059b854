import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { MqttBroker } from "../../server/broker/MqttBroker.js";
import { Blinker } from "../../server/cleaner/Blinker.js";
import { MqttBus } from "../../server/mqtt/MqttBus.js";
import { InFlightCounter } from "../../server/InFlightCounter.js";
import { VirtualClock } from "../../shared/clock.js";
import { silentLogger } from "../../shared/logger.js";
import type { Ctrl } from "../../shared/messages.js";
import { topics } from "../../shared/topics.js";
import { eventually } from "../helpers/eventually.js";

const account = { username: "svc", password: "a-long-service-password" };

/** The blinker over a real broker: ctrlMsg(blinker, on|off) in, ctrlEvent(hueLamp, on|off) out. */
describe("Blinker", () => {
  const clock = new VirtualClock();
  let broker: MqttBroker;
  let blinkerBus: MqttBus;
  let probe: MqttBus;
  let blinker: Blinker;
  const lamp: string[] = [];
  const inFlight = new InFlightCounter(); // counts what the blinker's connection receives

  beforeAll(async () => {
    broker = new MqttBroker({ host: "127.0.0.1", port: 0, logger: silentLogger, credentials: [account] });
    const url = `mqtt://127.0.0.1:${await broker.start()}`;
    const bus = (id: string) => new MqttBus({ url, clientId: id, ...account, logger: silentLogger });
    blinkerBus = new MqttBus({ url, clientId: "blinker", ...account, logger: silentLogger, inFlight });
    probe = bus("probe");
    await blinkerBus.start();
    await probe.start();
    await probe.subscribe(topics.ctrl("hueLamp"), (m) => lamp.push(m.payload));
    blinker = new Blinker({ bus: blinkerBus, clock, logger: silentLogger, blinkMs: 500, lamp: "hueLamp" });
    await blinker.start();
    await eventually(() => lamp.length === 1, "the lamp off at start");
  });

  afterAll(async () => {
    blinker.stop();
    await blinkerBus.stop();
    await probe.stop();
    await broker.stop();
  });

  const send = (payload: "on" | "off") =>
    probe.publish(topics.ctrl("blinker"), { target: "blinker", payload } satisfies Ctrl);

  it("leaves the lamp off when not cleaning", () => {
    expect(lamp).toEqual(["off"]);
    clock.advance(5000);
    expect(blinker.blinking).toBe(false);
  });

  it("alternates on and off every blinkMs while on, and leaves the lamp off after off", async () => {
    await send("on");
    await eventually(() => blinker.blinking, "the blinker to start");
    for (let i = 0; i < 4; i++) clock.advance(500);
    await eventually(() => lamp.length === 6, "five lamp events");
    expect(lamp).toEqual(["off", "on", "off", "on", "off", "on"]);
    await send("off");
    await eventually(() => !blinker.blinking && lamp.length === 7, "the blinker to stop");
    clock.advance(5000);
    await send("on"); // a marker round trip: nothing else came in between
    await eventually(() => lamp.length === 8, "the next on");
    expect(lamp.slice(6)).toEqual(["off", "on"]);
  });

  it("ignores a second on while blinking (one timer only)", async () => {
    const before = inFlight.received;
    await send("on");
    await eventually(() => inFlight.received > before, "the blinker to receive the second on");
    clock.advance(500);
    await eventually(() => lamp.length === 9, "one blink");
    expect(lamp.at(-1)).toBe("off");
    expect(clock.pending()).toBe(1);
  });
});

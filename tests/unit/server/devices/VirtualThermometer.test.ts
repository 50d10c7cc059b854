import { describe, expect, it } from "vitest";
import { rampProfile } from "../../../../server/devices/ThermometerProfile.js";
import { VirtualClockSensor } from "../../../../server/devices/VirtualClockSensor.js";
import { VirtualThermometer } from "../../../../server/devices/VirtualThermometer.js";
import { VirtualClock } from "../../../../shared/clock.js";
import { silentLogger } from "../../../../shared/logger.js";
import { FakeBus } from "./FakeBus.js";

const values = (bus: FakeBus) => bus.on("ddr/sensors/thermometer").map((r) => (r as { value: number }).value);

describe("VirtualThermometer", () => {
  it("publishes its profile every second on the injected clock, retained", async () => {
    const clock = new VirtualClock(5000);
    const bus = new FakeBus();
    const t = new VirtualThermometer({ bus, clock, logger: silentLogger, profile: rampProfile(20, 6) });
    await t.start();
    clock.advance(3000);
    expect(values(bus)).toEqual([20, 20.1, 20.2, 20.3].map((v) => expect.closeTo(v, 9) as unknown));
    expect(bus.sent.every((s) => s.retain)).toBe(true);
    expect(bus.last("ddr/sensors/thermometer")).toMatchObject({ origin: "thermometer", ts: 8000 });
    t.stop();
    clock.advance(5000);
    expect(values(bus)).toHaveLength(4);
  });

  it("a set value is published exactly, and a ramp goes on from it", async () => {
    const clock = new VirtualClock(0);
    const bus = new FakeBus();
    const t = new VirtualThermometer({ bus, clock, logger: silentLogger, profile: rampProfile(20, 6) });
    await t.start();
    clock.advance(1500);
    bus.deliver("ddr/devices/thermometer/set", { value: 27.123 });
    expect(values(bus).at(-1)).toBe(27.123);
    clock.advance(500);
    expect(values(bus).at(-1)).toBeCloseTo(27.173, 9);
    t.stop();
  });

  it("a constant thermometer holds a set value; bad set payloads are ignored", async () => {
    const clock = new VirtualClock(0);
    const bus = new FakeBus();
    const t = new VirtualThermometer({ bus, clock, logger: silentLogger, initial: 21.5 });
    await t.start();
    bus.deliver("ddr/devices/thermometer/set", { value: "hot" });
    bus.deliver("ddr/devices/thermometer/set", { value: 26 });
    clock.advance(10_000);
    expect(new Set(values(bus))).toEqual(new Set([21.5, 26]));
    expect(values(bus).at(-1)).toBe(26);
    t.stop();
  });
});

describe("VirtualClockSensor", () => {
  it("runs from its set time at the clock's pace (SIM_SPEED is the clock's)", async () => {
    const clock = new VirtualClock(0);
    const bus = new FakeBus();
    const c = new VirtualClockSensor({ bus, clock, logger: silentLogger, startMs: 10 * 3600_000 });
    await c.start();
    clock.advance(61_000);
    expect(bus.last("ddr/sensors/clock")).toMatchObject({ value: "10:01:01" });
    bus.deliver("ddr/devices/clock/set", { time: "22:59:59" });
    clock.advance(1000);
    expect(bus.last("ddr/sensors/clock")).toMatchObject({ value: "23:00:00" });
    c.stop();
  });
});

import { mkdtemp, rm, writeFile } from "node:fs/promises";
import http from "node:http";
import type { AddressInfo } from "node:net";
import os from "node:os";
import path from "node:path";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { ConfigError, loadConfig, type Config } from "../../../server/config.js";
import { startDevicesRole, type Component } from "../../../server/devices/DevicesRole.js";
import { startHueLamps } from "../../../server/devices/hue/startHueLamps.js";
import { VirtualClock } from "../../../shared/clock.js";
import { silentLogger } from "../../../shared/logger.js";
import type { HueLampStatus, HueMockLights } from "../../../shared/messages.js";
import { FakeBus } from "../../unit/server/devices/FakeBus.js";
import { eventually } from "../../helpers/eventually.js";

const LIGHTS = "ddr/devices/hueMock/lights";
const STATUS = "ddr/devices/hueLamp/status";
const THERMO = "ddr/sensors/thermometer";

async function boot(overrides: Partial<Config>) {
  const clock = new VirtualClock(0);
  const bus = new FakeBus();
  const config = loadConfig({}, { hueMockPort: 0, clockStart: "10:00", ...overrides });
  const deps = { config, bus, clock, logger: silentLogger, realTimeOfDayMs: 0 };
  const sensors = await startDevicesRole(deps);
  const lamps = await startHueLamps(deps);
  // the system runs the two as its devices and hue components, in this order
  const role = { components: [...sensors.components, ...lamps.components], hueMockPort: lamps.hueMockPort };
  return { clock, bus, role };
}

async function stop(role: { components: Component[] }) {
  for (const c of [...role.components].reverse()) await c.stop();
}

const turns = async (n = 50) => {
  for (let i = 0; i < n; i++) await new Promise<void>((r) => setImmediate(r));
};

describe("the devices role", () => {
  let dir: string;
  beforeAll(async () => {
    dir = await mkdtemp(path.join(os.tmpdir(), "ddr-devices-"));
  });
  afterAll(async () => {
    await rm(dir, { recursive: true, force: true });
  });

  it("by default runs the mock bridge with a generated user whitelisted, and shows its lamp live", async () => {
    const { clock, bus, role } = await boot({});
    try {
      expect(role.hueMockPort).toBeGreaterThan(0);
      await eventually(() => bus.on(STATUS).length > 0, "the lamp's first status");
      expect(bus.last(STATUS)).toMatchObject({
        reachable: true,
        on: false,
        error: null,
      } satisfies Partial<HueLampStatus>);
      expect(bus.last(LIGHTS)).toMatchObject({
        lights: [{ id: "1", on: false }, { id: "2" }, { id: "3" }],
        linkButton: false,
      });
      bus.deliver("ddr/ctrl/hueLamp", { target: "hueLamp", payload: "on" });
      await eventually(
        () => (bus.last(LIGHTS) as HueMockLights).lights[0]?.on === true,
        "the mock's lamp on",
      );
      await eventually(() => (bus.last(STATUS) as HueLampStatus).on === true, "the adapter's status on");
      expect(bus.sent.filter((s) => s.topic === LIGHTS || s.topic === STATUS).every((s) => s.retain)).toBe(
        true,
      );
      bus.deliver("ddr/devices/hueMock/linkbutton", { press: true });
      expect(bus.last(LIGHTS)).toMatchObject({ linkButton: true });
      const res = await fetch(`http://127.0.0.1:${role.hueMockPort}/api`, {
        method: "POST",
        body: '{"devicetype":"a#b"}',
      });
      expect(await res.json()).toEqual([
        { success: { username: expect.stringMatching(/^[0-9a-f]{40}$/) as unknown } },
      ]);
    } finally {
      await stop(role);
    }
    expect(clock.pending()).toBe(0);
    await expect(fetch(`http://127.0.0.1:${role.hueMockPort}/api`)).rejects.toThrow();
  });

  it("with HUE_BRIDGE_URL but no HUE_USERNAME: no mock, the lamp reported unusable, the rest runs", async () => {
    const { bus, role } = await boot({ hueBridgeUrl: "http://192.0.2.1" });
    try {
      expect(role.hueMockPort).toBeNull();
      expect(bus.last(STATUS)).toMatchObject({
        reachable: false,
        on: null,
        error: expect.stringMatching(/HUE_USERNAME.*hue:pair/) as unknown,
      });
      expect(bus.on(THERMO)).toHaveLength(1);
      expect(role.components.map((c) => c.name)).toEqual(["thermometer", "clock"]);
    } finally {
      await stop(role);
    }
  });

  it("a mock bridge that cannot listen leaves the lamp out, reported, and the rest runs", async () => {
    const squatter = http.createServer();
    await new Promise<void>((resolve) => squatter.listen(0, "127.0.0.1", resolve));
    const taken = (squatter.address() as AddressInfo).port;
    try {
      const { bus, role } = await boot({ hueMockPort: taken });
      try {
        expect(role.hueMockPort).toBeNull();
        expect(bus.last(STATUS)).toMatchObject({
          reachable: false,
          error: expect.stringMatching(
            /cannot listen on 127\.0\.0\.1:\d+ \(EADDRINUSE\): set HUE_MOCK_PORT/,
          ) as unknown,
        });
        expect(role.components.map((c) => c.name)).toEqual(["thermometer", "clock"]);
      } finally {
        await stop(role);
      }
    } finally {
      await new Promise((resolve) => squatter.close(resolve));
    }
  });

  it("THERMOMETER=ramp ramps from TEMPERATURE by THERMOMETER_RAMP per minute", async () => {
    const { clock, bus, role } = await boot({ thermometer: "ramp", temperature: 20, thermometerRamp: 2 });
    try {
      clock.advance(90_000);
      expect(bus.last(THERMO)).toMatchObject({ value: 23 });
    } finally {
      await stop(role);
    }
  });

  it("THERMOMETER=csv follows the file", async () => {
    const file = path.join(dir, "afternoon.csv");
    await writeFile(file, "seconds,celsius\n0,20\n60,26\n");
    const { clock, bus, role } = await boot({ thermometer: "csv", thermometerCsv: file });
    try {
      clock.advance(30_000);
      expect(bus.last(THERMO)).toMatchObject({ value: 23 });
      clock.advance(60_000);
      expect(bus.last(THERMO)).toMatchObject({ value: 26 });
    } finally {
      await stop(role);
    }
  });

  it.each([
    [{ thermometer: "csv" as const }, /^THERMOMETER_CSV: is required when THERMOMETER=csv$/],
    [
      { thermometer: "csv" as const, thermometerCsv: "/nonexistent/t.csv" },
      /^THERMOMETER_CSV: cannot read .*t\.csv \(ENOENT\)$/,
    ],
  ])("refuses %j at boot with a ConfigError naming the variable", async (overrides, message) => {
    const err = await boot(overrides).then(
      () => null,
      (e: unknown) => e,
    );
    expect(err).toBeInstanceOf(ConfigError);
    expect((err as Error).message).toMatch(message);
  });

  it("refuses a bad CSV naming the variable, the line and why, and leaves nothing running", async () => {
    const file = path.join(dir, "bad.csv");
    await writeFile(file, "0,20\n10,999\n");
    const clock = new VirtualClock(0);
    const config = loadConfig({}, { hueMockPort: 0, thermometer: "csv", thermometerCsv: file });
    await expect(
      startDevicesRole({ config, bus: new FakeBus(), clock, logger: silentLogger, realTimeOfDayMs: 0 }),
    ).rejects.toThrow(/^THERMOMETER_CSV: .*bad\.csv:2: celsius: must be -60\.\.100 \(got "999"\)$/);
    expect(clock.pending()).toBe(0);
  });

  it("THERMOMETER=weather publishes the weather API's temperature", async () => {
    const server = http.createServer((_req, res) =>
      res
        .writeHead(200, { "content-type": "application/json" })
        .end('{"current":{"time":"2024-06-01T10:00","temperature_2m":17.5}}'),
    );
    await new Promise<void>((resolve) => server.listen(0, "127.0.0.1", resolve));
    const url = `http://127.0.0.1:${(server.address() as AddressInfo).port}/v1/forecast`;
    const { bus, role } = await boot({ thermometer: "weather", weatherUrl: url });
    try {
      await eventually(() => bus.on(THERMO).length > 0, "a weather reading");
      expect(bus.last(THERMO)).toMatchObject({ origin: "thermometer", value: 17.5 });
      await turns();
    } finally {
      await stop(role);
      server.closeAllConnections();
      await new Promise((resolve) => server.close(resolve));
    }
  });
});

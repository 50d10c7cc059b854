import http from "node:http";
import type { AddressInfo } from "node:net";
import { afterEach, beforeEach, describe, expect, it } from "vitest";
import { WeatherThermometer } from "../../../server/devices/WeatherThermometer.js";
import { VirtualClock } from "../../../shared/clock.js";
import { FakeBus } from "../../unit/server/devices/FakeBus.js";
import { RecordingLogger } from "../../helpers/RecordingLogger.js";

/** A stand-in for api.open-meteo.com on 127.0.0.1: answers what the test queues, records what it was asked. */
class FixtureWeatherApi {
  readonly asked: URL[] = [];
  answers: Array<{ status: number; body: string } | "hang"> = [];
  private server = http.createServer((req, res) => {
    this.asked.push(new URL(req.url ?? "/", "http://x"));
    const next = this.answers.shift() ?? { status: 200, body: current(20) };
    if (next === "hang") return;
    res.writeHead(next.status, { "content-type": "application/json" }).end(next.body);
  });
  url = "";

  async start(): Promise<void> {
    await new Promise<void>((resolve) => this.server.listen(0, "127.0.0.1", resolve));
    this.url = `http://127.0.0.1:${(this.server.address() as AddressInfo).port}/v1/forecast`;
  }

  async stop(): Promise<void> {
    this.server.closeAllConnections();
    await new Promise((resolve) => this.server.close(resolve));
  }
}

const current = (celsius: number) =>
  JSON.stringify({
    latitude: 44.5,
    longitude: 11.34,
    current_units: { time: "iso8601", interval: "seconds", temperature_2m: "°C" },
    current: { time: "2024-06-01T10:00", interval: 900, temperature_2m: celsius },
  });

describe("WeatherThermometer (Open-Meteo, against a local fixture)", () => {
  let api: FixtureWeatherApi;
  let clock: VirtualClock;
  let bus: FakeBus;
  let log: RecordingLogger;
  let t: WeatherThermometer;

  const readings = () => bus.on("ddr/sensors/thermometer").map((r) => (r as { value: number }).value);
  const waitPoll = async () => {
    for (let i = 0; i < 20_000 && t.pending > 0; i++) await new Promise<void>((r) => setImmediate(r));
  };
  /** advance second by second, letting each poll finish */
  const runFor = async (ms: number) => {
    for (let done = 0; done < ms; done += 1000) {
      await waitPoll();
      clock.advance(1000);
    }
    await waitPoll();
  };

  beforeEach(async () => {
    api = new FixtureWeatherApi();
    await api.start();
    clock = new VirtualClock(0);
    bus = new FakeBus();
    log = new RecordingLogger();
    t = new WeatherThermometer({
      bus,
      clock,
      logger: log,
      url: api.url,
      latitude: 44.4949,
      longitude: 11.3426,
      pollMs: 60_000,
      timeoutMs: 5000,
    });
  });
  afterEach(async () => {
    t.stop();
    await api.stop();
  });

  it("asks for the place's current temperature and publishes it every second", async () => {
    api.answers = [
      { status: 200, body: current(23.4) },
      { status: 200, body: current(24.1) },
    ];
    await t.start();
    await waitPoll();
    expect(Object.fromEntries(api.asked[0]?.searchParams ?? [])).toEqual({
      latitude: "44.4949",
      longitude: "11.3426",
      current: "temperature_2m",
      temperature_unit: "celsius",
    });
    await runFor(5000);
    expect(readings()).toEqual([23.4, 23.4, 23.4, 23.4, 23.4, 23.4]);
    expect(bus.last("ddr/sensors/thermometer")).toEqual({ origin: "thermometer", value: 23.4, ts: 5000 });
    await runFor(55_000);
    expect(api.asked).toHaveLength(2);
    expect(readings().at(-1)).toBe(24.1);
  });

  it("keeps the last value while the API fails, then goes silent once it is too old, then recovers", async () => {
    api.answers = [
      { status: 200, body: current(18) },
      ...Array<{ status: number; body: string }>(3).fill({
        status: 500,
        body: '{"error":true,"reason":"maintenance"}',
      }),
      { status: 200, body: current(19) },
    ];
    await t.start();
    await runFor(60_000 * 3); // three failed polls at 1, 2, 3 minutes
    expect(readings().at(-1)).toBe(18);
    expect(log.messages("warn")).toEqual(["weather API failed; keeping the last temperature"]);
    expect(log.lines.find((l) => l.level === "warn")?.data).toEqual({ error: "HTTP 500: maintenance" });
    const before = readings().length;
    await runFor(1000);
    expect(readings().length).toBe(before); // 180 s old: not trusted any more (the cleaner will time out)
    await runFor(60_000);
    expect(readings().at(-1)).toBe(19);
    expect(log.messages("info")).toContain("weather API answers again");
  });

  it("gives up on a question that gets no answer, and asks again at the next poll", async () => {
    api.answers = ["hang", { status: 200, body: current(12) }];
    await t.start();
    for (let i = 0; i < 200 && api.asked.length === 0; i++) await new Promise<void>((r) => setImmediate(r));
    clock.advance(5000); // the timeout
    await waitPoll();
    expect(t.pending).toBe(0);
    expect(readings()).toEqual([]);
    await runFor(60_000);
    expect(readings().at(-1)).toBe(12);
  });

  it("cannot be set, and stop() leaves no timer", async () => {
    await t.start();
    await waitPoll();
    bus.deliver("ddr/devices/thermometer/set", { value: 30 });
    expect(readings().every((v) => v === 20)).toBe(true);
    expect(log.messages("warn")).toContain("the weather thermometer cannot be set; ignored");
    t.stop();
    expect(clock.pending()).toBe(0);
  });
});

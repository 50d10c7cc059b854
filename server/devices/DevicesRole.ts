import { randomBytes } from "node:crypto";
import { readFile } from "node:fs/promises";
import path from "node:path";
import type { Clock } from "../../shared/clock.js";
import type { Logger } from "../../shared/logger.js";
import type { HueLampStatus } from "../../shared/messages.js";
import { topics } from "../../shared/topics.js";
import { ConfigError, type Config } from "../config.js";
import type { MqttBus } from "../mqtt/MqttBus.js";
import type { Traffic } from "../mqtt/Traffic.js";
import { HueLampAdapter } from "./hue/HueLampAdapter.js";
import { HueRestClient } from "./hue/HueRestClient.js";
import { MockHueBridge } from "./hue-mock/MockHueBridge.js";
import {
  constantProfile,
  csvProfile,
  parseTemperatureCsv,
  rampProfile,
  type ThermometerProfile,
} from "./ThermometerProfile.js";
import { parseTimeOfDay } from "./timeOfDay.js";
import { VirtualClockSensor } from "./VirtualClockSensor.js";
import { VirtualThermometer } from "./VirtualThermometer.js";
import { WeatherThermometer } from "./WeatherThermometer.js";

export interface DevicesRoleDeps {
  config: Config;
  /** a started MQTT connection for the devices */
  bus: Pick<MqttBus, "subscribe" | "send">;
  clock: Clock;
  logger: Logger;
  /** the real time of day at boot, ms since midnight, used when CLOCK_START is unset */
  realTimeOfDayMs: number;
  /** where the HTTP requests in flight (Hue bridge, weather API) are counted, so tests wait for them */
  traffic?: Pick<Traffic, "addProbe">;
}

export interface Component {
  name: string;
  stop(): Promise<void> | void;
}

export interface DevicesRole {
  /** what to stop, in start order (stop them in reverse) */
  components: Component[];
  /** the embedded mock Hue bridge's port, or null when HUE_BRIDGE_URL names a real bridge */
  hueMockPort: number | null;
}

/** Hue v1 limits are real-world time; the clock runs SIM_SPEED times faster, so convert to clock ms. */
const HUE_MIN_INTERVAL_MS = 100;
const HUE_TIMEOUT_MS = 3000;
const WEATHER_TIMEOUT_MS = 10_000;

/**
 * The devices role: thermometer (virtual with a profile, or the weather), clock, and the lamp side: the Hue
 * adapter and, unless HUE_BRIDGE_URL names a real bridge, the embedded mock bridge on HUE_MOCK_PORT with
 * HUE_USERNAME (generated if unset) whitelisted. Each part talks only MQTT or HTTP, so any could move out.
 */
export async function startDevicesRole(deps: DevicesRoleDeps): Promise<DevicesRole> {
  const { config, bus, clock, logger } = deps;
  const real = (ms: number) => ms * config.simSpeed;
  const components: Component[] = [];
  try {
    const thermometer = await makeThermometer(deps, real);
    if (thermometer instanceof WeatherThermometer) deps.traffic?.addProbe(() => thermometer.pending);
    await thermometer.start();
    components.push({ name: "thermometer", stop: () => thermometer.stop() });

    const startMs = config.clockStart ? parseTimeOfDay(config.clockStart) : deps.realTimeOfDayMs;
    const clockSensor = new VirtualClockSensor({
      bus,
      clock,
      logger: logger.child({ component: "clock" }),
      startMs,
    });
    await clockSensor.start();
    components.push({ name: "clock", stop: () => clockSensor.stop() });

    const hueMockPort = await startLamp(deps, real, components);
    return { components, hueMockPort };
  } catch (err) {
    for (const c of components.reverse()) await c.stop();
    throw err;
  }
}

/**
 * The lamp side: the mock bridge (unless HUE_BRIDGE_URL is set) and the Hue adapter. Nothing here may keep
 * the system from cleaning: a mock that cannot listen or a missing username leaves the lamp out, reported on
 * the lamp's status topic and in the log. Returns the mock's port, or null.
 */
async function startLamp(
  deps: DevicesRoleDeps,
  real: (ms: number) => number,
  components: Component[],
): Promise<number | null> {
  const { config, bus, clock } = deps;
  const log = deps.logger.child({ component: "hue" });
  const unusable = (error: string, data: Record<string, unknown>) => {
    log.error(data, error);
    const status: HueLampStatus = { reachable: false, on: null, error, ts: Math.round(clock.now()) };
    bus.send(topics.hueLampStatus(), status, { retain: true });
    return null;
  };
  let bridgeUrl = config.hueBridgeUrl;
  let username = config.hueUsername;
  let hueMockPort: number | null = null;
  if (!bridgeUrl) {
    username ??= randomBytes(20).toString("hex");
    const mock = new MockHueBridge({
      host: config.hueMockHost,
      port: config.hueMockPort,
      clock,
      linkWindowMs: real(30_000),
      whitelist: [username],
      logger: deps.logger.child({ component: "hue-mock" }),
    });
    try {
      hueMockPort = await mock.start();
    } catch (err) {
      const code = (err as NodeJS.ErrnoException).code ?? (err as Error).message;
      const where = `${config.hueMockHost}:${config.hueMockPort}`;
      return unusable(`the mock Hue bridge cannot listen on ${where} (${code}): set HUE_MOCK_PORT`, {});
    }
    components.push({ name: "hue-mock", stop: () => mock.stop() });
    const publishLights = () =>
      bus.send(topics.hueMockLights(), mock.snapshot(clock.now()), { retain: true });
    mock.model.onChange(publishLights);
    await bus.subscribe(topics.hueMockLinkButton(), () => mock.model.pressLinkButton());
    publishLights();
    bridgeUrl = mock.url;
  }
  if (!username)
    return unusable("HUE_USERNAME is not set: pair with `npm run hue:pair -- --bridge URL` and set it", {
      bridge: bridgeUrl,
    });
  // A fleet: HUE_LIGHTS gives robots lights of their own; without it the one lamp (HUE_LIGHT) follows the
  // default robot (ROBOT_ID), and the other robots' blinkers drive no lamp.
  const lights = config.hueLights
    ? Object.entries(config.hueLights).map(([robot, light]) => ({ robot, light, ownLamp: true }))
    : [{ robot: config.robotId, light: config.hueLight, ownLamp: false }];
  for (const { robot, light, ownLamp } of lights) {
    // one client per lamp: stopping a lamp aborts its client's requests, never another lamp's
    const client = new HueRestClient({ bridgeUrl, username, clock, timeoutMs: real(HUE_TIMEOUT_MS) });
    const lamp = new HueLampAdapter({
      bus,
      client,
      light,
      brightness: config.hueBrightness,
      clock,
      logger: ownLamp ? log.child({ robot }) : log,
      minIntervalMs: real(HUE_MIN_INTERVAL_MS),
      retryMs: real(250),
      maxRetryMs: real(5000),
      follows: { robot, defaultRobot: config.robotId },
      ownLamp,
    });
    deps.traffic?.addProbe(() => client.pending);
    await lamp.start();
    components.push({ name: ownLamp ? `hue-${robot}` : "hue", stop: () => lamp.stop() });
  }
  return hueMockPort;
}

interface Thermometer {
  start(): Promise<void>;
  stop(): void;
}

async function makeThermometer(deps: DevicesRoleDeps, real: (ms: number) => number): Promise<Thermometer> {
  const { config, bus, clock } = deps;
  const logger = deps.logger.child({ component: "thermometer" });
  if (config.thermometer === "weather")
    return new WeatherThermometer({
      bus,
      clock,
      logger,
      url: config.weatherUrl,
      latitude: config.weatherLatitude,
      longitude: config.weatherLongitude,
      pollMs: real(config.weatherPollMs),
      timeoutMs: real(WEATHER_TIMEOUT_MS),
    });
  return new VirtualThermometer({ bus, clock, logger, profile: await profileOf(config) });
}

async function profileOf(config: Config): Promise<ThermometerProfile> {
  switch (config.thermometer) {
    case "ramp":
      return rampProfile(config.temperature, config.thermometerRamp);
    case "csv": {
      if (!config.thermometerCsv) throw new ConfigError("THERMOMETER_CSV: is required when THERMOMETER=csv");
      const file = path.resolve(config.thermometerCsv);
      let text: string;
      try {
        text = await readFile(file, "utf8");
      } catch (err) {
        throw new ConfigError(
          `THERMOMETER_CSV: cannot read ${file} (${(err as NodeJS.ErrnoException).code ?? "error"})`,
        );
      }
      try {
        return csvProfile(parseTemperatureCsv(text, config.thermometerCsv));
      } catch (err) {
        throw new ConfigError(`THERMOMETER_CSV: ${(err as Error).message}`);
      }
    }
    case "constant":
    case "weather": // not a profile: makeThermometer builds the WeatherThermometer instead
      return constantProfile(config.temperature);
  }
}

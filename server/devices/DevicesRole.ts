import { readFile } from "node:fs/promises";
import path from "node:path";
import type { Clock } from "../../shared/clock.js";
import type { Logger } from "../../shared/logger.js";
import { ConfigError, type Config } from "../config.js";
import type { MqttBus } from "../mqtt/MqttBus.js";
import type { InFlightCounter } from "../InFlightCounter.js";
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
  inFlight?: Pick<InFlightCounter, "addProbe">;
}

export interface Component {
  name: string;
  stop(): Promise<void> | void;
}

export interface DevicesRole {
  /** what to stop, in start order (stop them in reverse) */
  components: Component[];
}

/** The weather API's limit is real-world time; the clock runs SIM_SPEED times faster: clock ms. */
const WEATHER_TIMEOUT_MS = 10_000;

/**
 * The devices role's sensors: the thermometer (virtual with a profile, or the weather) and the clock (the
 * lamp side is startHueLamps). Each talks only MQTT or HTTP, so either could move out.
 */
export async function startDevicesRole(deps: DevicesRoleDeps): Promise<DevicesRole> {
  const { config, bus, clock, logger } = deps;
  const real = (ms: number) => ms * config.simSpeed;
  const components: Component[] = [];
  try {
    const thermometer = await makeThermometer(deps, real);
    const unprobe =
      thermometer instanceof WeatherThermometer
        ? deps.inFlight?.addProbe(() => thermometer.pending)
        : undefined;
    await thermometer.start();
    components.push({
      name: "thermometer",
      stop: () => {
        thermometer.stop();
        unprobe?.();
      },
    });

    const startMs = config.clockStart ? parseTimeOfDay(config.clockStart) : deps.realTimeOfDayMs;
    const clockSensor = new VirtualClockSensor({
      bus,
      clock,
      logger: logger.child({ component: "clock" }),
      startMs,
    });
    await clockSensor.start();
    components.push({ name: "clock", stop: () => clockSensor.stop() });

    return { components };
  } catch (err) {
    for (const c of components.reverse()) await c.stop();
    throw err;
  }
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

import type { Clock } from "../../shared/clock.js";
import type { Logger } from "../../shared/logger.js";
import type { Config } from "../config.js";
import type { MqttBus } from "../mqtt/MqttBus.js";
import { parseTimeOfDay } from "./timeOfDay.js";
import { VirtualClockSensor } from "./VirtualClockSensor.js";
import { VirtualThermometer } from "./VirtualThermometer.js";

export interface DevicesRoleDeps {
  config: Config;
  /** a started MQTT connection for the devices */
  bus: MqttBus;
  clock: Clock;
  logger: Logger;
  /** the real time of day at boot, ms since midnight, used when CLOCK_START is unset */
  realTimeOfDayMs: number;
}

export interface Component {
  name: string;
  stop(): Promise<void> | void;
}

/** The devices role: the virtual thermometer and clock (and, later, the lamp side). Returns what to stop. */
export async function startDevicesRole(deps: DevicesRoleDeps): Promise<Component[]> {
  const { config, bus, clock, logger } = deps;
  const started: Component[] = [];
  const thermometer = new VirtualThermometer({
    bus,
    clock,
    logger: logger.child({ component: "thermometer" }),
    initial: config.temperature,
  });
  await thermometer.start();
  started.push({ name: "thermometer", stop: () => thermometer.stop() });
  const startMs = config.clockStart ? parseTimeOfDay(config.clockStart) : deps.realTimeOfDayMs;
  const clockSensor = new VirtualClockSensor({ bus, clock, logger: logger.child({ component: "clock" }), startMs });
  await clockSensor.start();
  started.push({ name: "clock", stop: () => clockSensor.stop() });
  return started;
}

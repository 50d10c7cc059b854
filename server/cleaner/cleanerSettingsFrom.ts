import { TILE_MS, TURN_MS } from "../../shared/robot.js";
import type { RuntimeSettings } from "../../shared/settings.js";
import type { Config } from "../config.js";
import type { CleanerSettings } from "./session/index.js";

/** The cleaner's settings at boot: the config's runtime settings on the robot's fixed timings. */
export function cleanerSettingsFrom(config: Config): CleanerSettings {
  const fixed = {
    tileMs: TILE_MS,
    turnMs: TURN_MS,
    moveTimeoutMs: config.moveTimeoutMs,
    // a physical robot has a front bumper only: it never backs onto a tile nobody has seen
    reverseIntoUnknown: config.robot === "virtual",
  };
  return withRuntimeSettings(fixed, runtimeSettingsFrom(config));
}

/** The settings an admin may change at run time, as the config sets them until one does. */
export function runtimeSettingsFrom(config: Config): RuntimeSettings {
  return {
    maxTemperature: config.maxTemperature,
    window: { from: config.windowFrom, to: config.windowTo },
    startDistance: config.startDistance,
    sensorTimeoutMs: config.sensorTimeoutMs,
    blinkMs: config.blinkMs,
    strategy: config.strategy,
    useMap: config.useMap,
  };
}

/** `base` with the runtime settings in force (PUT /api/settings); the blinker's blinkMs is not the cleaner's. */
export function withRuntimeSettings(
  base: Omit<CleanerSettings, keyof Omit<RuntimeSettings, "blinkMs">>,
  runtime: RuntimeSettings,
): CleanerSettings {
  return {
    ...base,
    maxTemperature: runtime.maxTemperature,
    window: runtime.window,
    startDistance: runtime.startDistance,
    sensorTimeoutMs: runtime.sensorTimeoutMs,
    strategy: runtime.strategy,
    useMap: runtime.useMap,
  };
}

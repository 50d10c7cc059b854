import { describe, expect, it } from "vitest";
import { cleanerSettingsFrom } from "../../../server/cleaner/cleanerSettingsFrom.js";
import { ConfigError, loadConfig } from "../../../server/config.js";

describe("config", () => {
  it("has the documented defaults", () => {
    const c = loadConfig({});
    expect(c).toMatchObject({
      port: 3000,
      mqttPort: 1883,
      simPort: 8999,
      hueMockPort: 8000,
      dataDir: "./data",
      mapsDir: "./maps",
      simSpeed: 1,
      roles: ["broker", "console", "cleaner", "robot", "sim", "devices"],
      maxTemperature: 25,
      windowFrom: "06:00",
      windowTo: "23:00",
    });
    expect(c.mqttUrl).toBeUndefined();
  });

  it("reads the environment variables", () => {
    const c = loadConfig({
      PORT: "8080",
      SIM_SPEED: "10",
      ROLES: "cleaner, robot",
      MQTT_URL: "mqtt://broker:1883",
      USE_MAP: "false",
    });
    expect(c).toMatchObject({
      port: 8080,
      simSpeed: 10,
      roles: ["cleaner", "robot"],
      mqttUrl: "mqtt://broker:1883",
      useMap: false,
    });
  });

  it.each([
    [{ PORT: "99999" }, /^PORT: must be 0-65535 \(got "99999"\)$/],
    [{ PORT: "abc" }, /^PORT: /],
    [{ SIM_SPEED: "0" }, /^SIM_SPEED: must be > 0/],
    [{ ROLES: "broker,toaster" }, /^ROLES: each role must be one of/],
    [{ MQTT_URL: "http://x" }, /^MQTT_URL: /],
    [{ ADMIN_PASSWORD: "short" }, /^ADMIN_PASSWORD: must be at least 8 characters/],
    [{ CLOCK_START: "25:00" }, /^CLOCK_START: must be a time of day/],
    [{ ROBOT_ID: "Robot/1" }, /^ROBOT_ID: /],
    [{ USE_MAP: "yes" }, /^USE_MAP: must be true or false/],
    [{ MOVE_TIMEOUT_MS: "100" }, /^MOVE_TIMEOUT_MS: must be >= 500 \(got "100"\)$/],
  ])("refuses %j with one line naming the variable", (env, message) => {
    expect(() => loadConfig(env)).toThrow(ConfigError);
    expect(() => loadConfig(env)).toThrow(message);
  });

  it("gives the cleaner its move timeout: 5 s unless MOVE_TIMEOUT_MS says otherwise", () => {
    expect(cleanerSettingsFrom(loadConfig({})).moveTimeoutMs).toBe(5000);
    expect(cleanerSettingsFrom(loadConfig({ MOVE_TIMEOUT_MS: "600000" })).moveTimeoutMs).toBe(600_000);
  });

  it("lets programmatic overrides win over the environment", () => {
    expect(loadConfig({ PORT: "8080" }, { port: 0 }).port).toBe(0);
  });
});

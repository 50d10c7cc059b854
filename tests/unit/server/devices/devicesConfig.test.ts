import { describe, expect, it } from "vitest";
import { ConfigError, loadConfig } from "../../../../server/config.js";

describe("the devices' configuration", () => {
  it("defaults to the embedded mock bridge, light 1, a constant thermometer, Bologna's weather", () => {
    const c = loadConfig({});
    expect(c).toMatchObject({
      hueMockHost: "127.0.0.1",
      hueLight: "1",
      hueBrightness: 254,
      thermometer: "constant",
      thermometerRamp: 0.5,
      weatherLatitude: 44.4949,
      weatherLongitude: 11.3426,
      weatherUrl: "https://api.open-meteo.com/v1/forecast",
      weatherPollMs: 600_000,
    });
    expect(c.hueBridgeUrl).toBeUndefined();
    expect(c.hueUsername).toBeUndefined();
  });

  it("reads the devices' variables", () => {
    const c = loadConfig({
      HUE_BRIDGE_URL: "http://192.168.1.20",
      HUE_USERNAME: "GSxh7uv0cmBh-hpZ4Vtdh4rLXo2fB8bURNF-zrAu",
      HUE_LIGHT: "3",
      HUE_BRIGHTNESS: "167",
      THERMOMETER: "csv",
      THERMOMETER_CSV: "temps.csv",
      THERMOMETER_RAMP: "-0.25",
      WEATHER_LATITUDE: "-33.87",
      WEATHER_LONGITUDE: "151.21",
      WEATHER_POLL_MS: "60000",
    });
    expect(c).toMatchObject({
      hueBridgeUrl: "http://192.168.1.20",
      hueLight: "3",
      hueBrightness: 167,
      thermometer: "csv",
      thermometerCsv: "temps.csv",
      thermometerRamp: -0.25,
      weatherLatitude: -33.87,
      weatherPollMs: 60_000,
    });
  });

  it.each([
    [{ HUE_BRIDGE_URL: "192.168.1.20" }, /^HUE_BRIDGE_URL: must be a URL/],
    [{ HUE_USERNAME: "a/b" }, /^HUE_USERNAME: must be the username hue:pair printed/],
    [{ HUE_LIGHT: "lamp" }, /^HUE_LIGHT: must be a Hue light id/],
    [{ HUE_BRIGHTNESS: "255" }, /^HUE_BRIGHTNESS: must be 1-254/],
    [{ THERMOMETER: "sauna" }, /^THERMOMETER: must be constant, ramp, csv or weather/],
    [{ WEATHER_LATITUDE: "91" }, /^WEATHER_LATITUDE: must be -90\.\.90/],
    [{ WEATHER_POLL_MS: "10" }, /^WEATHER_POLL_MS: must be >= 1000/],
  ])("refuses %j with one line naming the variable", (env, message) => {
    expect(() => loadConfig(env)).toThrow(ConfigError);
    expect(() => loadConfig(env)).toThrow(message);
  });
});

import { describe, expect, it } from "vitest";
import { openMeteoUrl, parseOpenMeteo } from "../../../../server/devices/openMeteo.js";

describe("Open-Meteo", () => {
  it("asks for the current 2 m temperature in °C at the place", () => {
    const url = new URL(openMeteoUrl("https://api.open-meteo.com/v1/forecast", 44.4949, 11.3426));
    expect(url.origin + url.pathname).toBe("https://api.open-meteo.com/v1/forecast");
    expect(Object.fromEntries(url.searchParams)).toEqual({
      latitude: "44.4949",
      longitude: "11.3426",
      current: "temperature_2m",
      temperature_unit: "celsius",
    });
  });

  it("reads the current temperature", () => {
    const body = JSON.stringify({
      latitude: 44.5,
      longitude: 11.34,
      current_units: { time: "iso8601", interval: "seconds", temperature_2m: "°C" },
      current: { time: "2024-06-01T10:00", interval: 900, temperature_2m: 23.4 },
    });
    expect(parseOpenMeteo(200, body)).toEqual({
      ok: true,
      value: { celsius: 23.4, time: "2024-06-01T10:00" },
    });
  });

  it.each([
    [
      400,
      '{"error":true,"reason":"Latitude must be in range of -90 to 90°. Given: 100.0."}',
      /^HTTP 400: Latitude must be in range/,
    ],
    [502, "<html>bad gateway</html>", /^HTTP 502, not JSON$/],
    [200, '{"current":{"time":"x"}}', /^unexpected answer: current\.temperature_2m: /],
    [
      200,
      '{"current":{"time":"x","temperature_2m":71.6},"current_units":{"temperature_2m":"°F"}}',
      /current_units\.temperature_2m/,
    ],
    [200, '{"current":{"time":"x","temperature_2m":900}}', /^unexpected answer: current\.temperature_2m: /],
  ])("refuses HTTP %i %s", (status, body, message) => {
    const r = parseOpenMeteo(status, body);
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.error).toMatch(message);
  });
});

import { z } from "zod";
import type { Parsed } from "../../shared/validation.js";
import { describeZodError } from "../../shared/validation.js";
import { MAX_CELSIUS, MIN_CELSIUS } from "./ThermometerProfile.js";

/** The Open-Meteo forecast query for the current 2 m air temperature at a place, in °C. */
export function openMeteoUrl(base: string, latitude: number, longitude: number): string {
  const url = new URL(base);
  url.searchParams.set("latitude", String(latitude));
  url.searchParams.set("longitude", String(longitude));
  url.searchParams.set("current", "temperature_2m");
  url.searchParams.set("temperature_unit", "celsius");
  return url.toString();
}

const CurrentSchema = z.looseObject({
  current: z.looseObject({
    time: z.string(),
    temperature_2m: z.number().min(MIN_CELSIUS).max(MAX_CELSIUS),
  }),
  current_units: z.looseObject({ temperature_2m: z.literal("°C") }).optional(),
});

export interface WeatherNow {
  celsius: number;
  /** the API's own time of the value (ISO local time of the place) */
  time: string;
}

/**
 * Read an Open-Meteo answer: `{"current":{"time":"2024-06-01T10:00","temperature_2m":21.3},…}` on 200;
 * `{"error":true,"reason":"Latitude must be in range of -90 to 90°. Given: 100.0."}` on 400.
 */
export function parseOpenMeteo(status: number, body: string): Parsed<WeatherNow> {
  let data: unknown;
  try {
    data = JSON.parse(body);
  } catch {
    return { ok: false, error: `HTTP ${status}, not JSON` };
  }
  if (status !== 200) {
    const reason = (data as { reason?: unknown } | null)?.reason;
    return {
      ok: false,
      error: `HTTP ${status}${typeof reason === "string" ? `: ${reason.slice(0, 200)}` : ""}`,
    };
  }
  const parsed = CurrentSchema.safeParse(data);
  if (!parsed.success) return { ok: false, error: `unexpected answer: ${describeZodError(parsed.error)}` };
  return { ok: true, value: { celsius: parsed.data.current.temperature_2m, time: parsed.data.current.time } };
}

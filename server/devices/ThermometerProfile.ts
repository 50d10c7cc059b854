/**
 * How the virtual thermometer's temperature moves with time: a pure function from ms since the thermometer
 * started (on its clock, so at SIM_SPEED and in virtual time) to °C.
 */
export interface ThermometerProfile {
  readonly kind: "constant" | "ramp" | "csv";
  valueAt(elapsedMs: number): number;
}

export const MIN_CELSIUS = -60;
export const MAX_CELSIUS = 100;

const clamp = (v: number) => Math.min(MAX_CELSIUS, Math.max(MIN_CELSIUS, v));

export function constantProfile(celsius: number): ThermometerProfile {
  return { kind: "constant", valueAt: () => clamp(celsius) };
}

/** from `celsius`, `perMinute` °C per minute (negative cools), held at the sensor's range */
export function rampProfile(celsius: number, perMinute: number): ThermometerProfile {
  return { kind: "ramp", valueAt: (ms) => clamp(celsius + (perMinute * ms) / 60_000) };
}

export interface CsvPoint {
  /** ms since start */
  at: number;
  celsius: number;
}

/** through the points, linear in between, the first value before them and the last after them */
export function csvProfile(points: readonly CsvPoint[]): ThermometerProfile {
  if (points.length === 0) throw new RangeError("a CSV profile needs at least one point");
  return {
    kind: "csv",
    valueAt: (ms) => {
      const first = points[0] as CsvPoint;
      if (ms <= first.at) return first.celsius;
      for (let i = 1; i < points.length; i++) {
        const b = points[i] as CsvPoint;
        if (ms <= b.at) {
          const a = points[i - 1] as CsvPoint;
          return a.celsius + ((b.celsius - a.celsius) * (ms - a.at)) / (b.at - a.at);
        }
      }
      return (points[points.length - 1] as CsvPoint).celsius;
    },
  };
}

export class TemperatureCsvError extends Error {
  constructor(message: string) {
    super(message);
    this.name = "TemperatureCsvError";
  }
}

/**
 * A temperature CSV: one `seconds,celsius` line per point, seconds since boot strictly increasing. Blank
 * lines and `#` comments are skipped, and a first line that is not numbers is taken as a header. A bad line
 * throws naming the file, the line and why: `temps.csv:3: celsius: must be -60..100 (got "300")`.
 */
export function parseTemperatureCsv(text: string, file = "CSV"): CsvPoint[] {
  const points: CsvPoint[] = [];
  const lines = text.split(/\r?\n/);
  for (let i = 0; i < lines.length; i++) {
    const line = (lines[i] ?? "").trim();
    if (line === "" || line.startsWith("#")) continue;
    const where = `${file}:${i + 1}`;
    const cells = line.split(/\s*[,;]\s*/);
    if (cells.length !== 2)
      throw new TemperatureCsvError(
        `${where}: must be "seconds,celsius" (got ${JSON.stringify(line.slice(0, 40))})`,
      );
    const [secText, celText] = cells as [string, string];
    const seconds = Number(secText);
    const celsius = Number(celText);
    if (points.length === 0 && secText !== "" && Number.isNaN(seconds) && Number.isNaN(celsius)) continue; // header
    if (secText === "" || !Number.isFinite(seconds) || seconds < 0)
      throw new TemperatureCsvError(
        `${where}: seconds: must be a number >= 0 (got ${JSON.stringify(secText)})`,
      );
    if (celText === "" || !Number.isFinite(celsius) || celsius < MIN_CELSIUS || celsius > MAX_CELSIUS)
      throw new TemperatureCsvError(
        `${where}: celsius: must be ${MIN_CELSIUS}..${MAX_CELSIUS} (got ${JSON.stringify(celText)})`,
      );
    const last = points[points.length - 1];
    if (last && seconds * 1000 <= last.at)
      throw new TemperatureCsvError(`${where}: seconds: must be after the previous line's ${last.at / 1000}`);
    points.push({ at: seconds * 1000, celsius });
  }
  if (points.length === 0) throw new TemperatureCsvError(`${file}: has no "seconds,celsius" line`);
  return points;
}

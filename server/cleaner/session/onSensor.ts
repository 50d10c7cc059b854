import type { ClockReading, SonarReading, ThermometerReading } from "../../../shared/messages.js";
import { arrive } from "./arrive.js";
import { insideWindow } from "./insideWindow.js";
import { isRunning, type Readings, type Session, type Transition } from "./Session.js";
import { stopRun } from "./stopRun.js";

function record(
  readings: Readings,
  r: SonarReading | ThermometerReading | ClockReading,
  at: number,
): Readings {
  switch (r.origin) {
    case "thermometer":
      return { ...readings, temperature: { value: r.value, at } };
    case "clock":
      return { ...readings, clock: { value: r.value, at } };
    case "sonar1":
      return { ...readings, sonar1: { value: r.value.distance, at } };
    case "sonar2":
      return { ...readings, sonar2: { value: r.value.distance, at } };
  }
}

/**
 * A sensor reading is always recorded (the console shows the conditions). While running, a temperature
 * above the limit stops the run (R-TempKo), a time outside the window too (R-TimeKo), and sonar2 may
 * complete a robot waiting at the end-point (R-End).
 */
export function onSensor(
  session: Session,
  reading: SonarReading | ThermometerReading | ClockReading,
  now: number,
): Transition {
  const next: Session = { ...session, readings: record(session.readings, reading, now) };
  if (!isRunning(next)) return { session: next, effects: [] };
  const { maxTemperature, window } = next.settings;
  if (reading.origin === "thermometer" && reading.value > maxTemperature) {
    const message = `temperature ${reading.value.toFixed(1)} °C rose above the ${maxTemperature.toFixed(1)} °C limit`;
    return stopRun(next, "temperature", message, now);
  }
  if (reading.origin === "clock" && !insideWindow(reading.value, window))
    return stopRun(
      next,
      "time",
      `the time ${reading.value} left the ${window.from}–${window.to} window`,
      now,
    );
  if (reading.origin === "sonar2" && next.arrivedAt !== null && next.inFlight === null)
    return arrive(next, now);
  return { session: next, effects: [] };
}

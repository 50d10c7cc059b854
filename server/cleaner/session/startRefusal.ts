import { insideWindow } from "./insideWindow.js";
import { isRunning, type Session } from "./Session.js";
import { staleReading } from "./staleReading.js";

/** 3.5 → "3.5", 1 → "1" */
function tiles(n: number): string {
  return String(Math.round(n * 10) / 10);
}

/**
 * Why a START must be refused, as a sentence for the person who pressed it, or null to accept. The checks
 * run in a fixed order (R-Start, R-TempOk, R-TimeOk, fresh sensors, robot link), the first failure wins.
 */
export function startRefusal(session: Session, now: number): string | null {
  const { readings, settings, robotConnected } = session;
  if (isRunning(session)) return "already cleaning";
  const sonar1 = readings.sonar1?.value ?? null;
  if (sonar1 === null) return "the robot is not at the start point: sonar1 does not see it";
  if (sonar1 > settings.startDistance)
    return `the robot is not at the start point: sonar1 sees it ${tiles(sonar1)} tiles away, more than ${tiles(settings.startDistance)}`;
  const temperature = readings.temperature;
  if (!temperature) return "no reading from the thermometer yet";
  if (temperature.value > settings.maxTemperature)
    return `temperature ${temperature.value.toFixed(1)} °C is above the ${settings.maxTemperature.toFixed(1)} °C limit`;
  const clock = readings.clock;
  if (!clock) return "no reading from the clock yet";
  const { from, to } = settings.window;
  if (!insideWindow(clock.value, settings.window))
    return `the time ${clock.value} is outside the ${from}–${to} window`;
  const stale = staleReading(session, now);
  if (stale) return stale;
  if (!robotConnected) return "the robot is not connected";
  return null;
}

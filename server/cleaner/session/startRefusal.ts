import { insideWindow } from "./insideWindow.js";
import { isRunning, type Session } from "./Session.js";
import { staleReading } from "./staleReading.js";

/** 3.5 → "3.5", 1 → "1" */
function tiles(n: number): string {
  return String(Math.round(n * 10) / 10);
}

/**
 * Every reason a START must be refused, as sentences for the person who pressed it; none: accept. All that
 * hold are given (not only the first), in a fixed order (R-Start, R-TempOk, R-TimeOk, fresh sensors, robot
 * link), so one look says everything to fix.
 */
export function startRefusal(session: Session, now: number): string[] {
  const { readings, settings, robotConnected } = session;
  if (isRunning(session)) return ["already cleaning"];
  const reasons: string[] = [];
  const sonar1 = readings.sonar1?.value ?? null;
  if (sonar1 === null) reasons.push("the robot is not at the start point: sonar1 does not see it");
  else if (sonar1 > settings.startDistance)
    reasons.push(
      `the robot is not at the start point: sonar1 sees it ${tiles(sonar1)} tiles away, more than ${tiles(settings.startDistance)}`,
    );
  const temperature = readings.temperature;
  if (!temperature) reasons.push("no reading from the thermometer yet");
  else if (temperature.value > settings.maxTemperature)
    reasons.push(
      `temperature ${temperature.value.toFixed(1)} °C is above the ${settings.maxTemperature.toFixed(1)} °C limit`,
    );
  const clock = readings.clock;
  const { from, to } = settings.window;
  if (!clock) reasons.push("no reading from the clock yet");
  else if (!insideWindow(clock.value, settings.window))
    reasons.push(`the time ${clock.value} is outside the ${from}–${to} window`);
  const stale = staleReading(session, now);
  if (stale) reasons.push(stale);
  if (!robotConnected) reasons.push("the robot is not connected");
  return reasons;
}

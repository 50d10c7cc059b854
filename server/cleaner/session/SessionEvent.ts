import type {
  ClockReading,
  Cmd,
  RobotEvent,
  SonarReading,
  ThermometerReading,
} from "../../../shared/messages.js";

/** Everything the session reacts to; `now` is the shell's clock (ms) when the event arrived. */
export type SessionEvent =
  /** START / STOP from the console; `savedMap` is loaded by the shell at START when useMap */
  | { type: "cmd"; cmd: Cmd; now: number; savedMap: string[] | null }
  | { type: "sensor"; reading: SonarReading | ThermometerReading | ClockReading; now: number }
  | { type: "robot"; event: RobotEvent; now: number }
  /** mirrors ctrlEvent(hueLamp|robotLed) */
  | { type: "lamp"; payload: "on" | "off"; now: number }
  /** the shell sends one every 250 ms of clock time: sensor, move and sonar2 timeouts, back-offs */
  | { type: "tick"; now: number };

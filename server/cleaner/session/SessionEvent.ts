import type {
  ClockReading,
  Cmd,
  RobotEvent,
  SonarReading,
  ThermometerReading,
} from "../../../shared/messages.js";
import type { RoomInfo } from "../../../shared/scene.js";

/** Everything the session reacts to; `now` is the shell's clock (ms) when the event arrived. */
export type SessionEvent =
  /** START / STOP from the console; `savedMap` is loaded by the shell at START when useMap */
  | { type: "cmd"; cmd: Cmd; now: number; savedMap: string[] | null }
  | { type: "sensor"; reading: SonarReading | ThermometerReading | ClockReading; now: number }
  | { type: "robot"; event: RobotEvent; now: number }
  /** mirrors ctrlEvent(hueLamp|robotLed) */
  | { type: "lamp"; payload: "on" | "off"; now: number }
  /** the simulated room put the robot on `room`'s start pose (a carry-back, a room switch); `savedMap` is that room's */
  | { type: "placed"; room: RoomInfo; user: string; now: number; savedMap: string[] | null }
  /** the timer the session asked for (a `timer` effect) is due: sensor, move and sonar2 timeouts, back-offs */
  | { type: "tick"; now: number };

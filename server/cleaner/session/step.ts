import { carriedBack } from "./carriedBack.js";
import { onRobotEvent } from "./onRobotEvent.js";
import { onSensor } from "./onSensor.js";
import { onTick } from "./onTick.js";
import { isRunning, type Session, type Transition } from "./Session.js";
import type { SessionEvent } from "./SessionEvent.js";
import { startRun } from "./startRun.js";
import { stopRun } from "./stopRun.js";

/**
 * The cleaner's state machine (idle → cleaning → returning → done | stopped): one event in, the next
 * session and the effects for the shell out. Pure: no I/O, no clock but the event's `now`.
 */
export function step(session: Session, event: SessionEvent): Transition {
  switch (event.type) {
    case "cmd": {
      const { cmd, now } = event;
      if (cmd.cmd === "start") return startRun(session, cmd, event.savedMap, now);
      const ok = { type: "reply", reply: { id: cmd.id, ok: true } } as const;
      if (!isRunning(session)) return { session, effects: [ok] };
      return stopRun(session, "user", `stopped by ${cmd.user}`, now, [ok]);
    }
    case "sensor":
      return onSensor(session, event.reading, event.now);
    case "robot":
      return onRobotEvent(session, event.event, event.now);
    case "lamp":
      return { session: { ...session, lamp: event.payload }, effects: [] };
    case "tick":
      return onTick(session, event.now);
    case "placed":
      return carriedBack(session, event.room, event.user, event.savedMap);
  }
}

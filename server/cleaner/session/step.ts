import { carriedBack } from "./carriedBack.js";
import { onRobotEvent } from "./onRobotEvent.js";
import { onSensor } from "./onSensor.js";
import { onTick } from "./onTick.js";
import { nextDeadline } from "./nextDeadline.js";
import { isRunning, type Session, type Transition } from "./Session.js";
import type { SessionEvent } from "./SessionEvent.js";
import { startRun } from "./startRun.js";
import { stopRun } from "./stopRun.js";

/**
 * The cleaner's state machine (idle → cleaning → returning → done | stopped): one event in, the next
 * session and the effects for the shell out. Pure: no I/O, no clock but the event's `now`. Its last effect
 * is a `timer` whenever the moment it next needs the clock changed (and after a tick, which used the timer
 * up, while it needs one): the shell holds that one timer, and none while the session needs none.
 */
export function step(session: Session, event: SessionEvent): Transition {
  const out = react(session, event);
  const at = nextDeadline(out.session);
  // a tick used the timer up: one is asked for again even when the deadline stayed (a timer a little early)
  const usedUp = event.type === "tick" && at !== null;
  if (!usedUp && at === nextDeadline(session)) return out;
  return { session: out.session, effects: [...out.effects, { type: "timer", at }] };
}

function react(session: Session, event: SessionEvent): Transition {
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

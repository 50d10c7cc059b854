import type { RobotState } from "../../../shared/state.js";
import { reachable } from "../planner/reachable.js";
import { isWalkableCode, type TileMap } from "../planner/TileMap.js";
import { insideWindow } from "./insideWindow.js";
import type { Session } from "./Session.js";
import { startRefusal } from "./startRefusal.js";

/** A map's last progress, with the tiles it counted (the reachable ones) and whether it began on a walkable tile. */
interface Counted {
  mask: Uint8Array;
  fromWalkable: boolean;
  value: number;
}

/**
 * The state goes out after every event (each sensor second too) but the map changes only when a tile does:
 * a map's progress is kept with it, and reused while the robot stands on a walkable tile of the part it
 * counted (a walkable tile's reachable tiles are its whole connected part, so any other walkable tile of that
 * part counts the same tiles). Maps are immutable, so a kept value never goes stale; it goes with its map.
 */
const counted = new WeakMap<TileMap, Counted>();

/** Cleaned share of the tiles known to be reachable from the robot (walkable and connected to it). */
function progress(session: Session): number {
  if (session.phase === "done") return 1;
  const { map } = session;
  const at = map.index(session.pose);
  const walkable = isWalkableCode(map.cells.charCodeAt(at));
  const kept = counted.get(map);
  if (kept && kept.fromWalkable && walkable && kept.mask[at] === 1) return kept.value;
  const mask = reachable(map, session.pose);
  let known = 0;
  let cleaned = 0;
  for (let i = 0; i < mask.length; i++) {
    if (mask[i] === 0) continue;
    const code = map.cells.charCodeAt(i);
    if (isWalkableCode(code)) known++;
    if (map.cells[i] === "1") cleaned++;
  }
  const value = known === 0 ? 0 : Math.min(1, cleaned / known);
  counted.set(map, { mask, fromWalkable: walkable, value });
  return value;
}

/** The state published retained on ddr/{robot}/state (shared/state.ts). */
export function toRobotState(session: Session, robotId: string, now: number): RobotState {
  const { room, settings, readings, pose } = session;
  const temperature = readings.temperature?.value ?? null;
  const clock = readings.clock?.value ?? null;
  return {
    robot: robotId,
    room: room.name,
    phase: session.phase,
    reason: session.reason,
    message: session.message,
    refusal: session.refusal ? { reasons: [...session.refusal.reasons], at: session.refusal.at } : null,
    startBlockers: startRefusal(session, now),
    pose: { col: pose.col, row: pose.row, facing: pose.facing },
    map: session.map.toRows(),
    progress: progress(session),
    plan: session.plan.map((c) => ({ col: c.col, row: c.row })),
    start: { ...room.start },
    end: { ...room.end },
    conditions: {
      temperature,
      clock,
      maxTemperature: settings.maxTemperature,
      window: { ...settings.window },
      temperatureOk: temperature !== null && temperature <= settings.maxTemperature,
      timeOk: clock !== null && insideWindow(clock, settings.window),
      sonar1: readings.sonar1?.value ?? null,
      sonar2: readings.sonar2?.value ?? null,
    },
    lamp: session.lamp,
    robotConnected: session.robotConnected,
    moves: session.moves,
    bumps: session.bumps,
    user: session.user,
    startedAt: session.startedAt,
    endedAt: session.endedAt,
    ts: now,
  };
}

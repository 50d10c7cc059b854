import { pathCells, type Path } from "../planner/Path.js";
import type { StrategyInput } from "../planner/strategies/GoalStrategy.js";
import { arrive } from "./arrive.js";
import type { Effect } from "./Effect.js";
import { sendMove } from "./sendMove.js";
import type { Session, Transition } from "./Session.js";
import { stopRun } from "./stopRun.js";

function inputOf(session: Session, now: number): StrategyInput {
  const { map, pose, room, memory, partway } = session;
  return { map, pose, room, memory, now, partway };
}

/** The robot stands part-way into a tile (Session.partway): back up onto its own tile first. */
function realign(session: Session, now: number, effects: Effect[]): Transition {
  const { partway } = session;
  const backing = { move: "s" as const, remainingMs: partway, failures: 0, retryAt: null };
  const sent = sendMove({ ...session, partway: 0, backing, plan: [] }, "s", partway, now);
  return { session: sent.session, effects: [...effects, ...sent.effects] };
}

/**
 * Send the first move of a fresh plan; the rest is re-planned after it (the map may change meanwhile). A
 * robot part-way into the tile ahead resumes a forward move for the rest of its time, goes backward onto
 * the tile behind in one move that long (backing up and the step back are one motion along the lane: a
 * move saved), and backs up before a turn (and is planned again once back).
 */
function follow(session: Session, path: Path, now: number, effects: Effect[]): Transition {
  const move = path.moves[0];
  if (move === undefined) throw new Error(`the ${session.strategy.name} strategy returned an empty path`);
  const { tileMs, turnMs } = session.settings;
  if (session.partway > 0 && move !== "w" && move !== "s") return realign(session, now, effects);
  const ms =
    move === "w" ? Math.max(1, tileMs - session.partway) : move === "s" ? tileMs + session.partway : turnMs;
  const sent = sendMove({ ...session, plan: pathCells(path) }, move, ms, now);
  return { session: sent.session, effects: [...effects, ...sent.effects] };
}

/**
 * Decide and send the next move of a running session with no move in flight: the strategy's next goal while
 * cleaning; once it reports the floor done, the way to the end-point (R-End), or a stop when obstacles cut
 * the end-point off (R-Obstacle). Re-planned after every move, because every move can change the map.
 */
export function driveOn(start: Session, now: number): Transition {
  let session: Session = { ...start, waitUntil: null };
  const effects: Effect[] = [];
  if (session.phase === "cleaning") {
    const out = session.strategy.next(inputOf(session, now));
    session = { ...session, map: out.map, memory: out.memory };
    const d = out.decision;
    if (d.kind === "goal") return follow(session, d.path, now, effects);
    if (d.kind === "wait") return { session: { ...session, waitUntil: d.until, plan: [] }, effects };
    session = { ...session, phase: "returning" };
    const { col, row } = session.room.end;
    effects.push({
      type: "log",
      level: "info",
      message: `cleaning finished (${session.map.count("1")} tiles), heading for the end-point (${col},${row})`,
    });
  }
  const { end } = session.room;
  if (session.pose.col === end.col && session.pose.row === end.row) {
    if (session.partway > 0) return realign(session, now, effects);
    const arrived = arrive(session, now);
    return { session: arrived.session, effects: [...effects, ...arrived.effects] };
  }
  const route = session.strategy.toEnd(inputOf(session, now));
  session = { ...session, map: route.map, memory: route.memory };
  const d = route.decision;
  if (d.kind === "goal") return follow(session, d.path, now, effects);
  if (d.kind === "wait") return { session: { ...session, waitUntil: d.until, plan: [] }, effects };
  const message = `the end-point (${end.col},${end.row}) cannot be reached: obstacles block every way`;
  const stopped = stopRun(session, "obstacle", message, now);
  return { session: stopped.session, effects: [...effects, ...stopped.effects] };
}

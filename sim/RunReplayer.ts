import { parseScene, type Scene } from "../shared/scene.js";
import type { RunFile, TimelineEntry } from "../shared/runFile.js";
import type { SimEvent, WorldPose } from "./simTypes.js";
import { World } from "./World.js";

/** Where a replay first differs from its recording: `expected` is the recording's, `got` the replay's. */
export interface Divergence {
  simTimeMs: number;
  expected: unknown;
  got: unknown;
}

export interface ReplayReport {
  ok: boolean;
  /** null when the replay gave exactly what the recording says happened */
  divergence: Divergence | null;
  /** what the replay gave */
  got: { events: number; bumps: number; visitedGrid: string[]; finalPose: Omit<WorldPose, "col" | "row"> };
}

/** A run file that cannot be re-simulated (a playback run; a timeline the world refuses). */
export class ReplayError extends Error {
  constructor(message: string) {
    super(message);
    this.name = "ReplayError";
  }
}

/** Told after each world input of a replay, the world as it is then (the player draws from it). */
export type ReplayObserver = (entry: TimelineEntry, world: World, events: readonly SimEvent[]) => void;

/**
 * Re-simulate a recorded run: a fresh World of the recorded scene, put in the recorded starting state, given
 * the recorded commands, carry-backs and check points at their sim times; its events, bump count, visited
 * grid and final pose are compared with the recording's, and the first difference is reported.
 *
 * It drives the World itself rather than a SimRunner on a VirtualClock: the World is a pure function of the
 * timed inputs, and the recording holds every input that mattered, including the live sim's off-grid ticks
 * (a SimRunner would add check points of its own, which the recorded run did not have).
 */
export function replayRun(file: RunFile, observe?: ReplayObserver): ReplayReport {
  const world = worldOf(file);
  const expected: SimEvent[] = [];
  const got: SimEvent[] = [];
  // the run's figures count from its START (the entries before it are what the recording began with)
  let started = !file.timeline.some((e) => e.type === "start");
  let bumps = 0;
  for (const entry of file.timeline) {
    let events: SimEvent[] = [];
    switch (entry.type) {
      case "command":
        world.command(entry.cmd, entry.t);
        events = world.advanceTo(entry.t);
        break;
      case "advance":
        events = world.advanceTo(entry.t);
        break;
      case "carryBack":
        // the room starts over at sim time 0 (World.carryBack); the entries after it count from there
        world.carryBack();
        events = world.advanceTo(world.time());
        break;
      case "start":
        started ||= true;
        break;
      case "event":
        expected.push(entry.event);
        break;
      case "stop":
      case "reply":
      case "sensor":
      case "cleaner":
      case "pose":
      case "bump":
        break;
    }
    got.push(...events);
    if (started) bumps += events.filter((e) => e.type === "collision").length;
    observe?.(entry, world, events);
  }
  const pose = world.pose();
  const finalPose = { x: pose.x, y: pose.y, heading: pose.heading, facing: pose.facing };
  const visitedGrid = world.visitedGrid();
  const report = (divergence: Divergence | null): ReplayReport => ({
    ok: divergence === null,
    divergence,
    got: { events: got.length, bumps, visitedGrid, finalPose },
  });
  const n = Math.max(expected.length, got.length);
  for (let i = 0; i < n; i++) {
    const e = expected[i] ?? null;
    const g = got[i] ?? null;
    if (e !== null && g !== null && sameEvent(e, g)) continue;
    return report({ simTimeMs: Math.min(e?.at ?? Infinity, g?.at ?? Infinity), expected: e, got: g });
  }
  const end = file.result.endT;
  const r = file.result;
  if (r.bumps !== bumps) return report({ simTimeMs: end, expected: { bumps: r.bumps }, got: { bumps } });
  if (!sameRows(r.visitedGrid, visitedGrid))
    return report({ simTimeMs: end, expected: { visitedGrid: r.visitedGrid }, got: { visitedGrid } });
  const p = r.finalPose;
  if (
    p.x !== finalPose.x ||
    p.y !== finalPose.y ||
    p.heading !== finalPose.heading ||
    p.facing !== finalPose.facing
  )
    return report({ simTimeMs: end, expected: { finalPose: r.finalPose }, got: { finalPose } });
  return report(null);
}

/** The recording's world at its starting state. */
export function worldOf(file: RunFile): World {
  if (file.kind !== "simulated" || file.world === null)
    throw new ReplayError("a physical robot's run is played back as it was reported, never re-simulated");
  const scene: Scene = parseScene(file.scene, "scene");
  const { stepMs, robotSpeed, base } = file.world;
  if (base.visited.length !== scene.room.rows || base.visited.some((r) => r.length !== scene.room.cols))
    throw new ReplayError(`world.base.visited: must be ${scene.room.rows} rows of ${scene.room.cols} tiles`);
  return World.fromRestState(scene, base, { stepMs, robotSpeed });
}

/** Field by field: a parsed file and the World need not list an event's fields in the same order. */
function sameEvent(a: SimEvent, b: SimEvent): boolean {
  const ka = Object.keys(a) as Array<keyof SimEvent>;
  return ka.length === Object.keys(b).length && ka.every((k) => a[k] === b[k]);
}

function sameRows(a: readonly string[], b: readonly string[]): boolean {
  return a.length === b.length && a.every((row, i) => row === b[i]);
}

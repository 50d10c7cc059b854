import { parseScene, type Scene } from "../../../shared/scene.js";
import type { SimEvent, WorldCommand } from "../../../sim/simTypes.js";
import { World, type WorldOptions } from "../../../sim/World.js";

/** A valid scene: an empty 8×8 room with the robot at (0,0) facing south, plus what the test adds. */
export function testScene(extra: Record<string, unknown> = {}): Scene {
  return parseScene(
    { name: "test", room: { cols: 8, rows: 8 }, robot: { col: 0, row: 0, facing: "s" }, ...extra },
    "test.json",
  );
}

/** A 1×1 ball rolling at 1 tile/s between two top-left corners in the same row. */
export function ballBetween(from: { x: number; y: number }, to: { x: number; y: number }, name = "ball") {
  return { name, w: 1, h: 1, speed: 1, path: [from, to] };
}

export function worldOf(extra: Record<string, unknown> = {}, options?: WorldOptions): World {
  return new World(testScene(extra), options);
}

/** Apply timed commands in order, then advance to `until`; returns every event. */
export function runScript(world: World, script: Array<[number, WorldCommand]>, until: number): SimEvent[] {
  const events: SimEvent[] = [];
  for (const [t, cmd] of script) {
    events.push(...world.advanceTo(t));
    world.command(cmd, t);
  }
  events.push(...world.advanceTo(until));
  return events;
}

/** Only the events of one type, narrowed. */
export function only<T extends SimEvent["type"]>(
  events: SimEvent[],
  type: T,
): Array<Extract<SimEvent, { type: T }>> {
  return events.filter((e): e is Extract<SimEvent, { type: T }> => e.type === type);
}

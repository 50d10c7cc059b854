import type { RobotState, SimSnapshot } from "../../../shared/state.js";

/**
 * Whether a message changes what the 3D room (or the 2D map) draws, so that a repeated message (a retained
 * one, a state re-published for its clock or temperature) does not cost a frame: idle means no frames at all.
 */

/** The robot, the moving obstacles, which furniture exists and which beams are lit. */
export function snapshotChangesDrawing(prev: SimSnapshot | null, next: SimSnapshot): boolean {
  if (!prev) return true;
  const a = prev.robot;
  const b = next.robot;
  if (a.x !== b.x || a.y !== b.y || a.heading !== b.heading) return true;
  if (prev.moving.length !== next.moving.length) return true;
  for (let i = 0; i < next.moving.length; i++) {
    const p = prev.moving[i];
    const q = next.moving[i];
    if (!p || !q || p.name !== q.name || p.x !== q.x || p.y !== q.y || p.w !== q.w || p.h !== q.h)
      return true;
  }
  if (prev.activeStatics.join("\n") !== next.activeStatics.join("\n")) return true;
  const lit = (s: SimSnapshot) => s.sonars.map((r) => `${r.name}:${r.distance !== null}`).join(",");
  return lit(prev) !== lit(next);
}

/** The 2D map (TileMap2D): its room, tiles, start and end, the believed pose and the plan. */
export function mapChangesDrawing(prev: RobotState | null, next: RobotState): boolean {
  if (!prev) return true;
  const cell = (c: { col: number; row: number }) => `${c.col},${c.row}`;
  return (
    prev.room !== next.room ||
    prev.pose.facing !== next.pose.facing ||
    cell(prev.pose) !== cell(next.pose) ||
    cell(prev.start) !== cell(next.start) ||
    cell(prev.end) !== cell(next.end) ||
    prev.plan.map(cell).join(" ") !== next.plan.map(cell).join(" ") ||
    prev.map.join("\n") !== next.map.join("\n")
  );
}

/** The map on the floor, the lamp, the plan, the run (a new run clears the trail) and the believed pose. */
export function stateChangesDrawing(prev: RobotState | null, next: RobotState): boolean {
  if (!prev) return true;
  const pose = (s: RobotState) => `${s.pose.col},${s.pose.row},${s.pose.facing}`;
  const plan = (s: RobotState) => s.plan.map((c) => `${c.col},${c.row}`).join(" ");
  return (
    prev.lamp !== next.lamp ||
    prev.startedAt !== next.startedAt ||
    pose(prev) !== pose(next) ||
    plan(prev) !== plan(next) ||
    prev.map.join("\n") !== next.map.join("\n")
  );
}

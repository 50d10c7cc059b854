import type { LegacyMovingObstacle } from "./LegacySceneSchema.js";
import { placeSpan, round6 } from "./legacyGeometry.js";

/** A 2018 moving obstacle is a sphere of radius 1 world unit (spec/virtual-robot-2018.md §1.5). */
export const SPHERE_DIAMETER = 2;

/** The room in tiles and how many tiles one 2018 world unit is on each axis. */
export interface RoomScale {
  cols: number;
  rows: number;
  ux: number;
  uy: number;
}

interface Point {
  x: number;
  y: number;
}

export type ConvertedMoving =
  | { kind: "moving"; w: number; h: number; speed: number; path: [Point, Point] }
  | { kind: "static"; x: number; y: number; w: number; h: number };

/**
 * A 2018 moving obstacle, `pos = base + sin(t * speed) * range` on each enabled axis (t in seconds, world
 * units), as a scene obstacle going back and forth at constant speed between base - range and base + range.
 * The swing is clipped to the room (the 2018 sphere just left the floor). The constant speed is the 2018
 * sphere's average speed over the part of the swing that is kept: with u = sin(ωt) it covers
 * [uLo, uHi] in (asin(uHi) - asin(uLo)) / |ω| seconds, so the lap time matches too. Unclipped, that is
 * (2/π)·|range|·|ω|; clipped to a small part of a huge swing ([BR]'s range 1000, speed -0.0008) it tends to
 * the 2018 peak speed |range·ω|, the drift one actually saw. The obstacle starts at the end it moves away
 * from, heading the way the 2018 one heads at t = 0; the 2018 one started in the middle.
 *
 * One that never moves (speed 0, range 0 or no axis) becomes a static box. `notes` say what was changed.
 */
export function convertMovingObstacle(
  o: LegacyMovingObstacle,
  { cols, rows, ux, uy }: RoomScale,
): { result: ConvertedMoving; notes: string[] } {
  const notes: string[] = [];
  const w = Math.min(cols, round6(SPHERE_DIAMETER * ux));
  const h = Math.min(rows, round6(SPHERE_DIAMETER * uy));
  const lo = { x: w / 2, y: h / 2 };
  const hi = { x: cols - w / 2, y: rows - h / 2 };
  const base = { x: o.position.x * cols, y: o.position.y * rows };
  const swing = { x: o.directionAxis.x ? o.range * ux : 0, y: o.directionAxis.y ? o.range * uy : 0 };
  const clampPoint = (p: Point): Point => ({
    x: Math.min(hi.x, Math.max(lo.x, p.x)),
    y: Math.min(hi.y, Math.max(lo.y, p.y)),
  });
  const asStatic = (c: Point): { result: ConvertedMoving; notes: string[] } => {
    const p = clampPoint(c);
    return {
      result: {
        kind: "static",
        x: placeSpan(p.x - w / 2, w, cols),
        y: placeSpan(p.y - h / 2, h, rows),
        w,
        h,
      },
      notes,
    };
  };

  for (const axis of ["x", "y"] as const) {
    if (swing[axis] !== 0 || (base[axis] >= lo[axis] && base[axis] <= hi[axis])) continue;
    base[axis] = Math.min(hi[axis], Math.max(lo[axis], base[axis]));
    notes.push(`moved inside the room along ${axis}`);
  }
  const reach = Math.hypot(swing.x, swing.y);
  if (reach === 0 || o.speed === 0) {
    notes.push("it never moves in 2018 (speed, range or directionAxis is 0): converted to a static obstacle");
    return asStatic(base);
  }

  // The part of u in [-1, 1] that keeps the whole sphere on the floor (a line clipped to a rectangle).
  let uLo = -1;
  let uHi = 1;
  for (const axis of ["x", "y"] as const) {
    if (swing[axis] === 0) continue;
    const a = (lo[axis] - base[axis]) / swing[axis];
    const b = (hi[axis] - base[axis]) / swing[axis];
    uLo = Math.max(uLo, Math.min(a, b));
    uHi = Math.min(uHi, Math.max(a, b));
  }
  const at = (u: number): Point => ({ x: base.x + u * swing.x, y: base.y + u * swing.y });
  let ends: [Point, Point];
  let speed: number;
  if ((uHi - uLo) * reach > 1e-6) {
    if (uLo > -1 || uHi < 1) notes.push("its swing is clipped to the room");
    ends = [at(uLo), at(uHi)];
    speed = ((uHi - uLo) * reach * Math.abs(o.speed)) / (Math.asin(uHi) - Math.asin(uLo));
  } else {
    // The whole swing lies beyond an edge: bring both of its ends onto the floor.
    ends = [clampPoint(at(-1)), clampPoint(at(1))];
    notes.push("its swing lies outside the room: moved inside");
    if (Math.hypot(ends[1].x - ends[0].x, ends[1].y - ends[0].y) <= 1e-6) {
      notes.push("it has no room left to move: converted to a static obstacle");
      return asStatic(ends[0]);
    }
    speed = (2 / Math.PI) * reach * Math.abs(o.speed);
  }
  if (o.speed < 0) ends.reverse();
  const corner = (p: Point): Point => ({
    x: placeSpan(p.x - w / 2, w, cols),
    y: placeSpan(p.y - h / 2, h, rows),
  });
  return {
    result: {
      kind: "moving",
      w,
      h,
      speed: Math.max(1e-6, round6(speed)),
      path: [corner(ends[0]), corner(ends[1])],
    },
    notes,
  };
}

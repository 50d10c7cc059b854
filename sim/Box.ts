/** An axis-aligned box in tile units: top-left corner (x, y), size w × h. */
export interface Box {
  x: number;
  y: number;
  w: number;
  h: number;
}

/**
 * Tolerance for edge contact. Positions come from sums of decimal fractions (0.1 + 0.2 …), so two edges
 * meant to coincide can differ in the last bits; within EPS they count as touching, and touching is not
 * overlapping (ARCHITECTURE.md §5: the robot may drive along a wall).
 */
export const EPS = 1e-9;

/** Strict overlap: boxes that only share an edge or a corner do not overlap. */
export function overlaps(a: Box, b: Box): boolean {
  return a.x < b.x + b.w - EPS && b.x < a.x + a.w - EPS && a.y < b.y + b.h - EPS && b.y < a.y + a.h - EPS;
}

/** The robot's body: a square of one tile centred on its position (a tile is the robot's size). */
export function robotBox(x: number, y: number): Box {
  return { x: x - 0.5, y: y - 0.5, w: 1, h: 1 };
}

/** True when the box pokes out of the cols × rows floor (strictly: lying against the border is inside). */
export function outsideFloor(b: Box, cols: number, rows: number): boolean {
  return b.x < -EPS || b.y < -EPS || b.x + b.w > cols + EPS || b.y + b.h > rows + EPS;
}

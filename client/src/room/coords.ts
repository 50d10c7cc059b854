import { Vector3 } from "three";
import type { Facing } from "../../../shared/tiles.js";

/**
 * Scene coordinates are tile units, x right, y down, origin at the floor's top-left corner
 * (ARCHITECTURE.md §5). In the 3D world one tile is one unit: scene x → world x, scene y → world z, and world
 * y is the height above the floor.
 */
export function toWorld(x: number, y: number, height = 0): Vector3 {
  return new Vector3(x, height, y);
}

/**
 * A snapshot's heading is degrees clockwise from north (scene -y, world -z). Models are built facing -z, and
 * a positive rotation about world y turns them counter-clockwise seen from above, hence the minus.
 */
export function headingToRotationY(headingDeg: number): number {
  return (-headingDeg * Math.PI) / 180;
}

export const FACING_HEADING: Record<Facing, number> = { n: 0, e: 90, s: 180, w: 270 };

/** Unit vector of a facing in scene coordinates. */
export function facingVector(facing: Facing): { dx: number; dy: number } {
  const rad = (FACING_HEADING[facing] * Math.PI) / 180;
  return { dx: Math.round(Math.sin(rad)), dy: Math.round(-Math.cos(rad)) };
}

import { FACING_DELTA, type Facing } from "./tiles.js";

/**
 * Distance along a sonar's beam from the sonar at (sx, sy) looking `facing` to the robot's centre (x, y),
 * in tiles rounded to 0.01, or null when the beam misses the robot: the robot's centre must lie strictly
 * within half a tile of the beam, ahead of the sonar (sim/README.md, "Sonars"). Shared by the sim, which
 * measures with it, and the cleaner, which predicts what sonar1 reads with the robot on its start pose.
 */
export function beamDistance(
  sonar: { x: number; y: number; facing: Facing },
  x: number,
  y: number,
): number | null {
  const { dc, dr } = FACING_DELTA[sonar.facing];
  const rx = x - sonar.x;
  const ry = y - sonar.y;
  const along = rx * dc + ry * dr;
  const across = Math.abs(rx * dr - ry * dc);
  if (along < 0 || across >= 0.5) return null;
  return Math.round(along * 100) / 100;
}

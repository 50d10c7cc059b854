import type { SimFrame } from "../shared/protocol/frames.js";
import type { SonarSpec } from "../shared/scene.js";
import { DEFAULT_TILE_WORLD_UNITS } from "./legacy/convertLegacyScene.js";
import type { SimEvent } from "./simTypes.js";

/** 2018 let one report per sonar through every 0.8 s (upstream issue #4; spec/virtual-robot-2018.md §1.4). */
export const SONAR_INTERVAL_2018_MS = 800;

/**
 * What a 2018 client hears of a World event, in the 2018 server's shape: a collision names the object and
 * nothing more; move ends were never reported (null). Sonar reports are sampled, not forwarded: see
 * SonarSampler2018 and `sonarFrame2018`. Refusals are errors to their sender, not events.
 */
export function frame2018(e: SimEvent): SimFrame | null {
  return e.type === "collision" ? { type: "collision", arg: { objectName: e.objectName } } : null;
}

/**
 * A sonar report as the 2018 page computed it: `Math.trunc(sonarCoord − playerCoord)` along the sensed axis,
 * in world units (a tile is DEFAULT_TILE_WORLD_UNITS, 2.5, the unit the 2018 scenes are converted with), so
 * signed: a sonar looking down (south) or right (east) sees the robot at a negative distance. `distance` is
 * the modern reading: tiles ahead of the sonar, to 0.01. Named as the 2018 scene named the sonar.
 */
export function sonarFrame2018(spec: SonarSpec, distance: number): SimFrame {
  const sign = spec.facing === "s" || spec.facing === "e" ? -1 : 1;
  // `+ 0` turns Math.trunc's -0 into 0
  const worldUnits = Math.trunc(sign * distance * DEFAULT_TILE_WORLD_UNITS) + 0;
  const axis = spec.facing === "n" || spec.facing === "s" ? "y" : "x";
  return {
    type: "sonar-activated",
    arg: { sonarName: spec.legacyName ?? spec.name, distance: worldUnits, axis },
  };
}

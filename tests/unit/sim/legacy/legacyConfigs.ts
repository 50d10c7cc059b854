import type { LegacySceneConfig } from "../../../../sim/legacy/LegacySceneSchema.js";

/** A valid 2018 config: a 25 × 25 floor (10 × 10 tiles), the player near the top-left, no obstacles. */
export function legacyConfig(extra: Partial<LegacySceneConfig> = {}): LegacySceneConfig {
  return {
    floor: { size: { x: 25, y: 25 } },
    player: { position: { x: 0.14, y: 0.2 }, speed: 0.2 },
    sonars: [
      { name: "sonar1", position: { x: 0.1, y: 0.05 }, senseAxis: { x: false, y: true } },
      { name: "sonar2", position: { x: 0.95, y: 0.9 }, senseAxis: { x: true, y: false } },
    ],
    movingObstacles: [],
    staticObstacles: [],
    ...extra,
  };
}

import { z } from "zod";
import { SceneError } from "../../shared/scene.js";
import { describeZodError } from "../../shared/validation.js";

/**
 * The 2018 ConfigurableThreejsApp scene configuration, `WebGLScene/sceneConfig.js`
 * (spec/virtual-robot-2018.md §1.5). As in 2018's `checkConfigValidity`, all five keys are required and every
 * position, centerPosition and static size is relative to the floor, in [0, 1]. Positions have (0,0) at the
 * top-left and (1,1) at the bottom-right, except the static obstacles', whose y axis is flipped (y = 1 is the
 * top edge). Fields 2018 did not read (dat.GUI leftovers, comments as keys) are ignored, as in 2018.
 */
// zod 4 refuses NaN and ±Infinity as numbers already.
const num = z.number();
const unit = num.refine((v) => v >= 0 && v <= 1, "must be between 0 and 1");
const relative = z.object({ x: unit, y: unit });
// Names travel in collision events (`objectName`), so they follow the scene format's rule for names.
const name = z
  .string()
  .regex(/^[A-Za-z0-9 _.-]{1,40}$/, "must be 1-40 letters, digits, spaces, '_', '.' or '-'");

const sonar = z.object({
  name,
  position: relative,
  senseAxis: z
    .object({ x: z.boolean(), y: z.boolean() })
    .refine((a) => a.x !== a.y, "exactly one of x and y must be true"),
});

const movingObstacle = z.object({
  name,
  position: relative,
  directionAxis: z.object({ x: z.boolean(), y: z.boolean() }),
  /** rad/s of `sin(t * speed)`, t in seconds; negative starts the other way */
  speed: num,
  /** world units; the swing is base ± range */
  range: num,
});

const staticObstacle = z.object({
  name,
  centerPosition: relative,
  size: relative,
});

export const LegacySceneSchema = z.object(
  {
    floor: z.object({
      size: z.object({
        x: num.refine((v) => v > 0, "must be > 0"),
        y: num.refine((v) => v > 0, "must be > 0"),
      }),
    }),
    player: z.object({
      position: relative,
      /** world units per animation frame in 2018; unused here (the robot moves at ROBOT_SPEED tiles/s) */
      speed: num.optional(),
    }),
    sonars: z.array(sonar),
    movingObstacles: z.array(movingObstacle),
    staticObstacles: z.array(staticObstacle),
  },
  { error: (iss) => (iss.input === undefined ? "is required" : "a 2018 scene config must be an object") },
);

export type LegacySceneConfig = z.infer<typeof LegacySceneSchema>;
export type LegacySonar = z.infer<typeof sonar>;
export type LegacyMovingObstacle = z.infer<typeof movingObstacle>;
export type LegacyStaticObstacle = z.infer<typeof staticObstacle>;

/**
 * Validate a 2018 scene config. `label` (usually the file name) starts every message:
 * `course.js: staticObstacles[1].size.x: must be between 0 and 1`.
 */
export function parseLegacyScene(data: unknown, label = "sceneConfig.js"): LegacySceneConfig {
  const result = LegacySceneSchema.safeParse(data);
  if (!result.success) throw new SceneError(`${label}: ${describeZodError(result.error)}`);
  return result.data;
}

/** A 2018 config rather than a scene: the two keys every 2018 config has and no scene has. */
export function looksLikeLegacyScene(data: unknown): boolean {
  return (
    typeof data === "object" && data !== null && !Array.isArray(data) && "floor" in data && "player" in data
  );
}

import { z } from "zod";
import { PhaseSchema, ReasonSchema } from "./messages.js";

const facing = z.enum(["n", "e", "s", "w"]);
const cell = z.object({ col: z.number().int(), row: z.number().int() });

/**
 * The cleaner's whole state, published retained on `ddr/{robot}/state` and served by
 * `GET /api/robots/{id}`. `map` is what the cleaner believes (0/1/x/t/p rows), not ground truth.
 */
export const RobotStateSchema = z.object({
  robot: z.string(),
  room: z.string(),
  phase: PhaseSchema,
  reason: ReasonSchema.nullable(),
  /** a sentence for people: why the last run stopped or ended, or what put the robot where it is */
  message: z.string().nullable(),
  /**
   * the last START refused since the last accepted one (null: none): every reason that held, and when
   * (the cleaner's clock, ms); the last run's phase, reason and message stay as they were
   */
  refusal: z
    .object({ reasons: z.array(z.string()), at: z.number() })
    .nullable()
    .optional(),
  /**
   * every reason a START would be refused right now, in the cleaner's own sentences (empty: it would be
   * accepted), so the console can disable START and say why before anyone presses it
   */
  startBlockers: z.array(z.string()).optional(),
  pose: z.object({ col: z.number().int(), row: z.number().int(), facing }),
  map: z.array(z.string()),
  /** cleaned share of the tiles known to be reachable, 0..1 */
  progress: z.number().min(0).max(1),
  /** the tiles the current plan will visit next, in order */
  plan: z.array(cell),
  start: cell,
  end: cell,
  conditions: z.object({
    temperature: z.number().nullable(),
    clock: z.string().nullable(),
    maxTemperature: z.number(),
    window: z.object({ from: z.string(), to: z.string() }),
    temperatureOk: z.boolean(),
    timeOk: z.boolean(),
    /** sonar distances in tiles, null when the beam is empty or nothing was heard yet */
    sonar1: z.number().nullable(),
    sonar2: z.number().nullable(),
  }),
  lamp: z.enum(["on", "off", "unknown"]),
  /** the Hue lamp's health as its adapter reports it; null when no adapter has reported (e.g. physical robot) */
  lampStatus: z.object({ reachable: z.boolean(), error: z.string().nullable() }).nullable().optional(),
  robotConnected: z.boolean(),
  moves: z.number().int(),
  bumps: z.number().int(),
  user: z.string().nullable(),
  startedAt: z.number().nullable(),
  endedAt: z.number().nullable(),
  ts: z.number(),
});
export type RobotState = z.infer<typeof RobotStateSchema>;

/** One ground-truth frame of the simulated room, for the 3D view (`ddr/{robot}/sim`). */
export const SimSnapshotSchema = z.object({
  /** simulated time, ms */
  t: z.number(),
  /** robot centre in tile units; heading in degrees clockwise from north (0 n, 90 e, 180 s, 270 w) */
  robot: z.object({ x: z.number(), y: z.number(), heading: z.number(), moving: z.boolean() }),
  moving: z.array(z.object({ name: z.string(), x: z.number(), y: z.number(), w: z.number(), h: z.number() })),
  /** names of the static obstacles that exist right now (see `activeMs`) */
  activeStatics: z.array(z.string()),
  sonars: z.array(z.object({ name: z.string(), distance: z.number().nullable() })),
  /** rows of 0/1: 1 where the robot's centre has entered the tile */
  visited: z.array(z.string()),
});
export type SimSnapshot = z.infer<typeof SimSnapshotSchema>;

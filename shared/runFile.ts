import { z } from "zod";
import { PhaseSchema } from "./messages.js";
import { SavedMapSchema } from "./savedMap.js";
import { SceneSchema } from "./scene.js";
import { RuntimeSettingsSchema } from "./settings.js";

/**
 * The run file (docs/replay.md): one cleaning run, enough to re-simulate it exactly. A "simulated" run
 * holds the room as it was, the world's state when the recording began and, with sim times, everything
 * that came into the simulated world from outside (the commands the sim received, the moments it was
 * brought forward, carry-backs) plus what the cleaner was told (START/STOP, sensor readings) and what it
 * believed; `event` entries and `result` are what happened, to check a replay against. A "playback" run
 * (a physical robot) has only the poses and events the robot reported: it is played back, never
 * re-simulated.
 */
const ms = z
  .number({ error: "must be a number" })
  .min(0, "must be >= 0")
  .refine(Number.isFinite, "must be finite");
const finite = z.number({ error: "must be a number" }).refine(Number.isFinite, "must be finite");
const int = z.number({ error: "must be a number" }).int("must be a whole number");
const facing = z.enum(["n", "e", "s", "w"], { error: "must be one of n, e, s, w" });
const text = z.string().max(500, "must be at most 500 characters");
const id = int.min(0, "must be >= 0").optional();
const concurrent = z.boolean({ error: "must be true or false" }).optional();
const rows = z.array(z.string().regex(/^[01]*$/, "must hold only 0 and 1"));

export const WorldCommandSchema = z.discriminatedUnion(
  "kind",
  [
    // `concurrent`: a 2018 client's command (sim/README.md, "Two dialects on one port")
    z.object({ kind: z.enum(["forward", "backward"]), ms: finite, id, concurrent }).strict(),
    z.object({ kind: z.enum(["turnLeft", "turnRight"]), ms, id, concurrent }).strict(),
    z.object({ kind: z.literal("halt"), id }).strict(),
  ],
  { error: "must be a command of kind forward, backward, turnLeft, turnRight or halt" },
);

const motionKind = z.enum(["forward", "backward", "turnLeft", "turnRight"]);

export const SimEventSchema = z.discriminatedUnion(
  "type",
  [
    z
      .object({
        type: z.literal("moveDone"),
        at: ms,
        id,
        kind: z.enum(["forward", "backward", "turnLeft", "turnRight", "halt"]),
        elapsedMs: ms,
        interrupted: z.enum(["halt", "replaced"]).optional(),
      })
      .strict(),
    z
      .object({
        type: z.literal("collision"),
        at: ms,
        objectName: text,
        id,
        kind: z.enum(["forward", "backward"]),
        elapsedMs: ms,
      })
      .strict(),
    z
      .object({
        type: z.literal("sonar"),
        at: ms,
        name: text,
        distance: ms.nullable(),
        axis: z.enum(["x", "y"]),
      })
      .strict(),
    z.object({ type: z.literal("ignored"), at: ms, id, kind: motionKind, reason: text }).strict(),
  ],
  { error: "must be a sim event of type moveDone, collision, sonar or ignored" },
);

const tileState = z.string().regex(/^[01xtp]$/, "must be one of 0, 1, x, t, p");

/** One entry of the timeline; `t` is the sim time (ms) at which it reached the world or the recorder. */
export const TimelineEntrySchema = z.discriminatedUnion(
  "type",
  [
    /** a command the sim received (replay applies it) */
    z.object({ type: z.literal("command"), t: ms, cmd: WorldCommandSchema }).strict(),
    /** the world was brought forward to t while the robot moved, off the physics step (replay does it too) */
    z.object({ type: z.literal("advance"), t: ms }).strict(),
    /** the robot was carried back to the room's start pose (replay does it too) */
    z.object({ type: z.literal("carryBack"), t: ms }).strict(),
    /** what the sim reported (replay compares) */
    z.object({ type: z.literal("event"), t: ms, event: SimEventSchema }).strict(),
    /** a console command the cleaner received */
    z.object({ type: z.enum(["start", "stop"]), t: ms, user: text.nullable() }).strict(),
    /** the cleaner's answer to START/STOP */
    z.object({ type: z.literal("reply"), t: ms, ok: z.boolean(), reason: text.nullable() }).strict(),
    /** a reading the cleaner was sent */
    z
      .object({
        type: z.literal("sensor"),
        t: ms,
        origin: z.enum(["thermometer", "clock"]),
        value: z.union([finite, text]),
      })
      .strict(),
    /** what the cleaner believed, when it changed: phase, progress, pose and the map tiles that changed */
    z
      .object({
        type: z.literal("cleaner"),
        t: ms,
        phase: PhaseSchema,
        progress: z.number().min(0).max(1),
        pose: z.object({ col: int, row: int, facing }).strict(),
        cells: z.array(z.tuple([int.min(0), int.min(0), tileState])),
      })
      .strict(),
    /** a physical robot's reported pose (playback runs) */
    z.object({ type: z.literal("pose"), t: ms, x: finite, y: finite, heading: finite }).strict(),
    /** a physical robot's reported collision (playback runs) */
    z.object({ type: z.literal("bump"), t: ms, object: text }).strict(),
  ],
  {
    error:
      "must be a timeline entry (command, advance, carryBack, event, start, stop, reply, sensor, cleaner, pose, bump)",
  },
);
export type TimelineEntry = z.infer<typeof TimelineEntrySchema>;

export const WorldBaseSchema = z
  .object({
    t: ms,
    x: finite,
    y: finite,
    facing,
    visited: rows,
    sonars: z.array(
      z.object({ name: text, reported: ms.nullable(), reportedAt: finite.nullable() }).strict(),
    ),
  })
  .strict();

export const MoveCountsSchema = z
  .object({
    forward: int.min(0),
    backward: int.min(0),
    turnLeft: int.min(0),
    turnRight: int.min(0),
    total: int.min(0),
  })
  .strict();

export const PoseSchema = z.object({ x: finite, y: finite, heading: finite, facing }).strict();

/** What happened, as the recording saw it: the figures a replay must give again. */
export const RunResultSchema = z
  .object({
    outcome: z.enum(["done", "stopped", "refused", "unfinished", "interrupted"]),
    reason: text.nullable(),
    /** sim time of START and of the end of the run */
    startT: ms,
    endT: ms,
    moves: MoveCountsSchema,
    bumps: int.min(0),
    /** ground truth at the end: `1` where the robot's centre entered the tile (empty for playback) */
    visitedGrid: rows,
    finalPose: PoseSchema,
  })
  .strict();
export type RunResult = z.infer<typeof RunResultSchema>;

export const RUN_FILE_FORMAT = "ddr-run";
export const RUN_FILE_VERSION = 1;

export const RunFileSchema = z
  .object({
    format: z.literal(RUN_FILE_FORMAT, { error: `must be "${RUN_FILE_FORMAT}"` }),
    version: z.literal(RUN_FILE_VERSION, { error: `must be ${RUN_FILE_VERSION}` }),
    kind: z.enum(["simulated", "playback"], { error: "must be simulated or playback" }),
    robot: z.string().regex(/^[a-z0-9-]{1,32}$/, "must be 1-32 lowercase letters, digits or '-'"),
    /** wall-clock ms (epoch) when the run began, as the recorder saw it */
    recordedAt: ms,
    strategy: z.enum(["default", "seed"], { error: "must be default or seed" }),
    /** the cleaner's settings at START, when the recorder knew them */
    settings: RuntimeSettingsSchema.nullable(),
    scene: SceneSchema,
    /** the saved map the cleaner loaded at START (null: none) */
    savedMap: SavedMapSchema.nullable(),
    /** how to rebuild the simulated world; null for playback */
    world: z
      .object({ stepMs: ms.refine((v) => v > 0, "must be > 0"), robotSpeed: finite, base: WorldBaseSchema })
      .strict()
      .nullable(),
    timeline: z.array(TimelineEntrySchema).max(5_000_000, "must have at most 5000000 entries"),
    result: RunResultSchema,
  })
  .strict()
  .superRefine((f, ctx) => {
    if ((f.kind === "simulated") !== (f.world !== null))
      ctx.addIssue({
        code: "custom",
        path: ["world"],
        message: "must be given for a simulated run, null for playback",
      });
    // Times never go back, except that a carry-back starts the room's sim time over at 0.
    let last = f.world?.base.t ?? 0;
    for (let i = 0; i < f.timeline.length; i++) {
      const entry = f.timeline[i] as TimelineEntry;
      if (entry.t < last) {
        ctx.addIssue({
          code: "custom",
          path: ["timeline", i, "t"],
          message: `must not go back in time (${entry.t} < ${last}${i === 0 ? ", the world's base time" : ""})`,
        });
        return;
      }
      last = entry.type === "carryBack" ? 0 : entry.t;
    }
  });
export type RunFile = z.infer<typeof RunFileSchema>;

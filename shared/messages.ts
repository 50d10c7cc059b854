import { z } from "zod";
import { HOUSE_COMPONENTS, ROBOT_COMPONENTS, ROBOT_ID_RE } from "./topics.js";

/**
 * Every MQTT payload of ARCHITECTURE.md §3 as a zod schema plus its type. Publishers build these types;
 * receivers validate with `parseWith` and drop (and count) what fails, never crash.
 */

const shortText = z.string().min(1).max(200);
export const robotIdSchema = z.string().regex(ROBOT_ID_RE, "must be 1-32 lowercase letters, digits or '-'");
/**
 * The robot a room sensor's reading or a ctrl message is about, in a fleet. Absent: the deployment's default
 * robot (ROBOT_ID), as a 2018 sonar or an older cleaner sends it (docs/fleet.md).
 */
const aboutRobot = robotIdSchema.optional();
export const ReasonSchema = z.enum([
  "user",
  "temperature",
  "time",
  "obstacle",
  "sensor-timeout",
  "robot-lost",
]);
export type StopReason = z.infer<typeof ReasonSchema>;

export const PhaseSchema = z.enum(["idle", "cleaning", "returning", "stopped", "done"]);
export type Phase = z.infer<typeof PhaseSchema>;

/** console → cleaner (seed: usercmd / ctrlAppl(go|halt)) */
export const CmdSchema = z
  .object({
    cmd: z.enum(["start", "stop"]),
    id: z.string().regex(/^[A-Za-z0-9-]{1,64}$/),
    /** the authenticated console user who pressed the button */
    user: z.string().min(1).max(64),
    /**
     * When the console sent it: its wall clock, ms since the epoch. The cleaner refuses a command too old to
     * be answered before the console gives up (shared/staleCommand.ts); absent (an older client): carried out.
     */
    ts: z.number().int().min(0).optional(),
  })
  .strict();
export type Cmd = z.infer<typeof CmdSchema>;

const roomCmdBase = {
  id: z.string().regex(/^[A-Za-z0-9-]{1,64}$/),
  /** the authenticated console user who asked */
  user: z.string().min(1).max(64),
  /** when the console sent it, as `Cmd.ts`: a carry-back or a room switch that comes late is refused too */
  ts: z.number().int().min(0).optional(),
};

/**
 * console → cleaner (`ddr/{robot}/room/cmd`), then cleaner → sim (`ddr/{robot}/sim/ctrl`), only while no
 * run is going on: carry the robot back onto the start pose (the person lifting it; not a robot command), or
 * load another room (`scene` is validated by the cleaner and again by the sim, parseScene). Answered on
 * `ddr/{robot}/cmd/reply` (cleaner → console) and `ddr/{robot}/sim/ctrl/reply` (sim → cleaner).
 */
export const RoomCmdSchema = z.discriminatedUnion("action", [
  z.object({ action: z.literal("carryBack"), ...roomCmdBase }).strict(),
  z.object({ action: z.literal("load"), ...roomCmdBase, scene: z.unknown() }).strict(),
]);
export type RoomCmd = z.infer<typeof RoomCmdSchema>;

/** cleaner → console: the answer to one command */
export const CmdReplySchema = z
  .object({
    id: z.string().max(64),
    ok: z.boolean(),
    /** a sentence a person understands, when ok is false */
    reason: z.string().max(300).nullable().optional(),
  })
  .strict();
export type CmdReply = z.infer<typeof CmdReplySchema>;

/** w forward, s backward, a turn left, d turn right, h halt (seed: moveRobot) */
export const MoveKindSchema = z.enum(["w", "s", "a", "d", "h"]);
export type MoveKind = z.infer<typeof MoveKindSchema>;

export const MoveSchema = z
  .object({
    move: MoveKindSchema,
    /** duration in ms; < 0 on w/s means "until a collision or a halt" */
    ms: z.number().int().min(-1).max(60_000),
    seq: z.number().int().min(0),
  })
  .strict();
export type Move = z.infer<typeof MoveSchema>;

/** robot adapter → cleaner */
export const RobotEventSchema = z.discriminatedUnion("type", [
  z
    .object({
      type: z.literal("collision"),
      object: shortText,
      /** the move that was interrupted, when there was one */
      seq: z.number().int().min(0).optional(),
      /** how long the interrupted move ran before it was stopped, so the cleaner can back up exactly */
      elapsedMs: z.number().min(0).optional(),
    })
    .strict(),
  z
    .object({
      type: z.literal("moveDone"),
      seq: z.number().int().min(0),
      /** the move was cut short (a halt, a newer move): how long it ran, so the cleaner knows where it stopped */
      elapsedMs: z.number().min(0).optional(),
    })
    .strict(),
  /** the adapter's link to the robot came up (true) or went down (false) */
  z.object({ type: z.literal("connection"), connected: z.boolean() }).strict(),
]);
export type RobotEvent = z.infer<typeof RobotEventSchema>;

const ts = z.number().int().min(0);

/** sonar1 / sonar2: distance in tiles from the sonar to the robot along the beam, null when the beam is empty */
export const SonarReadingSchema = z
  .object({
    origin: z.enum(["sonar1", "sonar2"]),
    value: z.object({ distance: z.number().min(0).nullable() }).strict(),
    ts,
    robot: aboutRobot,
  })
  .strict();
export type SonarReading = z.infer<typeof SonarReadingSchema>;

/** seed: sensorEvent(thermometer, V) — °C */
export const ThermometerReadingSchema = z
  .object({ origin: z.literal("thermometer"), value: z.number().min(-60).max(100), ts })
  .strict();
export type ThermometerReading = z.infer<typeof ThermometerReadingSchema>;

export const CLOCK_RE = /^([01]\d|2[0-3]):[0-5]\d:[0-5]\d$/;
/** seed: sensorEvent(clock, V) — local time of day HH:MM:SS */
export const ClockReadingSchema = z
  .object({ origin: z.literal("clock"), value: z.string().regex(CLOCK_RE), ts })
  .strict();
export type ClockReading = z.infer<typeof ClockReadingSchema>;

/** seed: ctrlMsg(blinker, on|off) and ctrlEvent(hueLamp|robotLed, on|off) */
export const CtrlSchema = z
  .object({
    target: z.enum(["blinker", "hueLamp", "robotLed"]),
    payload: z.enum(["on", "off"]),
    robot: aboutRobot,
  })
  .strict();
export type Ctrl = z.infer<typeof CtrlSchema>;

/** console → virtual thermometer: the new temperature, °C */
export const ThermometerSetSchema = z.object({ value: z.number().min(-60).max(100) }).strict();
export type ThermometerSet = z.infer<typeof ThermometerSetSchema>;

/** console → virtual clock: the new time of day; the clock then runs on from it */
export const ClockSetSchema = z
  .object({
    time: z
      .string()
      .regex(/^([01]\d|2[0-3]):[0-5]\d(:[0-5]\d)?$/, 'must be a time of day "HH:MM" or "HH:MM:SS"'),
  })
  .strict();
export type ClockSet = z.infer<typeof ClockSetSchema>;

/** Hue adapter → cleaner, console (retained on `ddr/devices/hueLamp/status`); the lamp never blocks cleaning */
export const HueLampStatusSchema = z
  .object({
    /** false once the bridge has failed to answer for the lamp several times in a row */
    reachable: z.boolean(),
    /** the lamp's state as the bridge last confirmed it; null before the first answer */
    on: z.boolean().nullable(),
    /** a sentence for people about the last problem (unauthorized user, unknown light, no answer), or null */
    error: z.string().max(300).nullable(),
    ts,
    /** the robot whose lamp this is (HUE_LIGHTS); absent: the house's one lamp, shown to every robot */
    robot: robotIdSchema.optional(),
  })
  .strict();
export type HueLampStatus = z.infer<typeof HueLampStatusSchema>;

/** embedded mock Hue bridge → console (retained on `ddr/devices/hueMock/lights`) */
export const HueMockLightsSchema = z
  .object({
    lights: z.array(
      z
        .object({
          id: z.string().max(8),
          name: z.string().max(64),
          on: z.boolean(),
          bri: z.number().int().min(1).max(254),
          reachable: z.boolean(),
        })
        .strict(),
    ),
    /** the link button was pressed less than 30 s ago: a POST /api now creates a user */
    linkButton: z.boolean(),
    ts,
  })
  .strict();
export type HueMockLights = z.infer<typeof HueMockLightsSchema>;

/** console → embedded mock Hue bridge: press the link button */
export const HueLinkButtonSchema = z.object({ press: z.literal(true) }).strict();
export type HueLinkButton = z.infer<typeof HueLinkButtonSchema>;

/** cleaner → console, browsers: one line of the robot's event log, for people */
export const LogEntrySchema = z
  .object({
    ts: ts,
    level: z.enum(["info", "warn"]),
    message: z.string().min(1).max(300),
    data: z.record(z.string(), z.unknown()).optional(),
  })
  .strict();
export type LogEntry = z.infer<typeof LogEntrySchema>;

/**
 * A component's presence (retained on `ddr/{robot}/presence/{component}` or `ddr/presence/{component}`):
 * `online: true` once it has started, `false` when it stops cleanly or, as its last will, when the broker
 * loses it. `at` is the component's clock ms when it said so; in a will, when it connected.
 */
export const PresenceSchema = z
  .object({
    component: z.enum([...ROBOT_COMPONENTS, ...HOUSE_COMPONENTS]),
    online: z.boolean(),
    at: ts,
  })
  .strict();
export type Presence = z.infer<typeof PresenceSchema>;

/** What the console knows of one robot's components: the latest presence of each that has said anything. */
export const RobotPresenceSchema = z.partialRecord(
  z.enum(ROBOT_COMPONENTS),
  z.object({ online: z.boolean(), at: ts }).strict(),
);
export type RobotPresence = z.infer<typeof RobotPresenceSchema>;

/** Home Assistant → console (`ddr/{robot}/ha/cmd`): START / STOP from HA's vacuum entity (docs/home-assistant.md) */
export const HaCmdSchema = z.object({ cmd: z.enum(["start", "stop"]) }).strict();
export type HaCmd = z.infer<typeof HaCmdSchema>;

/**
 * console → Home Assistant (`ddr/{robot}/ha/state`, retained): the one state topic of every entity of a
 * robot; `state` is one of HA's vacuum activities.
 */
export const HaStateSchema = z
  .object({
    state: z.enum(["cleaning", "docked", "idle", "returning", "error"]),
    /** % of the reachable floor cleaned in this run */
    progress: z.number().min(0).max(100),
    temperature: z.number().nullable(),
    /** the last finished run: `done`, or `stopped: <reason>` (null before the first) */
    last_run: z.string().nullable(),
    lamp: z.enum(["ON", "OFF"]),
  })
  .strict();
export type HaState = z.infer<typeof HaStateSchema>;

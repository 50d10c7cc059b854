import { describe, expect, it } from "vitest";
import {
  ClockReadingSchema,
  CmdReplySchema,
  CmdSchema,
  CtrlSchema,
  MoveSchema,
  RobotEventSchema,
  SonarReadingSchema,
  ThermometerReadingSchema,
} from "../../../shared/messages.js";
import { parseJsonWith, parseWith } from "../../../shared/validation.js";
import type { z } from "zod";

type Row = [name: string, schema: z.ZodType, payload: unknown, ok: boolean | string];

// Each payload of ARCHITECTURE §3: the documented examples pass; a bad one fails with the field named.
const rows: Row[] = [
  ["cmd start", CmdSchema, { cmd: "start", id: "a1", user: "alice" }, true],
  ["cmd unknown verb", CmdSchema, { cmd: "go", id: "a1", user: "alice" }, "cmd: "],
  [
    "cmd extra field (a move smuggled in)",
    CmdSchema,
    { cmd: "start", id: "a1", user: "a", move: "w" },
    "move",
  ],
  [
    "reply refused",
    CmdReplySchema,
    { id: "a1", ok: false, reason: "temperature 27.0 °C is above 25.0 °C" },
    true,
  ],
  ["move forward", MoveSchema, { move: "w", ms: 300, seq: 41 }, true],
  ["move until collision", MoveSchema, { move: "w", ms: -1, seq: 1 }, true],
  ["move bad kind", MoveSchema, { move: "x", ms: 300, seq: 41 }, "move: "],
  ["move negative seq", MoveSchema, { move: "w", ms: 300, seq: -1 }, "seq: "],
  ["collision", RobotEventSchema, { type: "collision", object: "table" }, true],
  [
    "collision with seq",
    RobotEventSchema,
    { type: "collision", object: "table", seq: 3, elapsedMs: 20 },
    true,
  ],
  ["moveDone", RobotEventSchema, { type: "moveDone", seq: 41 }, true],
  ["event unknown type", RobotEventSchema, { type: "teleport" }, "type: "],
  ["sonar1", SonarReadingSchema, { origin: "sonar1", value: { distance: 0.4 }, ts: 1 }, true],
  ["sonar empty beam", SonarReadingSchema, { origin: "sonar2", value: { distance: null }, ts: 1 }, true],
  [
    "sonar negative",
    SonarReadingSchema,
    { origin: "sonar1", value: { distance: -1 }, ts: 1 },
    "value.distance: ",
  ],
  ["thermometer", ThermometerReadingSchema, { origin: "thermometer", value: 21.5, ts: 5 }, true],
  ["thermometer string", ThermometerReadingSchema, { origin: "thermometer", value: "hot", ts: 5 }, "value: "],
  ["clock", ClockReadingSchema, { origin: "clock", value: "10:05:00", ts: 5 }, true],
  ["clock bad time", ClockReadingSchema, { origin: "clock", value: "24:05:00", ts: 5 }, "value: "],
  ["ctrl blinker", CtrlSchema, { target: "blinker", payload: "on" }, true],
  ["ctrl bad payload", CtrlSchema, { target: "hueLamp", payload: "maybe" }, "payload: "],
];

describe("message schemas", () => {
  it.each(rows)("%s", (_name, schema, payload, expected) => {
    const result = parseWith(schema, payload);
    if (expected === true) expect(result).toEqual({ ok: true, value: payload });
    else {
      expect(result.ok).toBe(false);
      if (!result.ok) expect(result.error).toContain(expected);
    }
  });

  it("reports invalid JSON as an error, not an exception", () => {
    const result = parseJsonWith(CmdSchema, "{nope");
    expect(result.ok).toBe(false);
    if (!result.ok) expect(result.error).toMatch(/^not valid JSON/);
  });
});

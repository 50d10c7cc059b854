import { describe, expect, it } from "vitest";
import { encodeCommand, moveToCommand } from "../../../shared/protocol/commands.js";
import { FrameDecoder } from "../../../shared/protocol/FrameCodec.js";
import { parseCommand } from "../../../sim/parseCommand.js";

const EXPECTED = "expected moveForward, moveBackward, turnLeft, turnRight or alarm";

describe("protocol: client commands", () => {
  it.each([
    [
      { type: "moveForward", arg: 300 },
      { kind: "forward", ms: 300 },
    ],
    [
      { type: "moveForward", arg: 300, id: 41 },
      { kind: "forward", ms: 300, id: 41 },
    ],
    [
      { type: "moveForward", arg: -1 },
      { kind: "forward", ms: -1 },
    ],
    [
      { type: "moveBackward", arg: 250.5, id: 0 },
      { kind: "backward", ms: 250.5, id: 0 },
    ],
    [
      { type: "turnLeft", arg: 800 },
      { kind: "turnLeft", ms: 800 },
    ],
    [{ type: "turnRight" }, { kind: "turnRight", ms: 300 }],
    [
      { type: "turnLeft", arg: 0 },
      { kind: "turnLeft", ms: 0 },
    ],
    [{ type: "alarm" }, { kind: "halt" }],
    [{ type: "alarm", arg: 1000 }, { kind: "halt" }],
    [
      { type: "alarm", arg: "anything", id: 5 },
      { kind: "halt", id: 5 },
    ],
    [
      { type: "moveForward", arg: 300, extra: true },
      { kind: "forward", ms: 300 },
    ],
  ])("accepts %j", (input, expected) => {
    expect(parseCommand(input)).toEqual({ ok: true, value: expected });
  });

  it.each([
    [null, 'a command must be a JSON object like {"type":"moveForward","arg":300}'],
    [[1, 2], 'a command must be a JSON object like {"type":"moveForward","arg":300}'],
    ["moveForward", 'a command must be a JSON object like {"type":"moveForward","arg":300}'],
    [{ arg: 300 }, `type: is required (${EXPECTED})`],
    [{ type: 5 }, `type: must be a string (${EXPECTED})`],
    [{ type: "fly" }, `unknown type "fly" (${EXPECTED})`],
    [{ type: "x".repeat(100) }, `unknown type "${"x".repeat(40)}" (${EXPECTED})`],
    [{ type: "moveForward" }, "moveForward: arg: is required"],
    [
      { type: "moveForward", arg: "300" },
      "moveForward: arg: must be a number (ms, < 0 for until a collision)",
    ],
    [{ type: "moveBackward", arg: 700_000 }, "moveBackward: arg: must be <= 600000"],
    [{ type: "turnRight", arg: -5 }, "turnRight: arg: must be >= 0"],
    [{ type: "turnLeft", arg: null }, "turnLeft: arg: must be a number (ms)"],
    [{ type: "moveForward", arg: 300, id: 1.5 }, "moveForward: id: must be an integer"],
    [{ type: "moveForward", arg: 300, id: -1 }, "moveForward: id: must be >= 0"],
    [{ type: "alarm", id: "a" }, "alarm: id: must be a number (an integer id)"],
  ])("refuses %j", (input, error) => {
    expect(parseCommand(input)).toEqual({ ok: false, error });
  });

  it("encodes commands as frames the decoder reads back", () => {
    const text = encodeCommand({ type: "moveForward", arg: 300, id: 4 }) + encodeCommand({ type: "alarm" });
    expect(text).toBe(';{"type":"moveForward","arg":300,"id":4};\n;{"type":"alarm"};\n');
    const values = new FrameDecoder().push(text).map((r) => (r.ok ? parseCommand(r.value) : r));
    expect(values).toEqual([
      { ok: true, value: { kind: "forward", ms: 300, id: 4 } },
      { ok: true, value: { kind: "halt" } },
    ]);
  });

  it.each([
    [
      { move: "w", ms: 500, seq: 1 },
      { type: "moveForward", arg: 500, id: 1 },
    ],
    [
      { move: "s", ms: -1, seq: 2 },
      { type: "moveBackward", arg: -1, id: 2 },
    ],
    [
      { move: "a", ms: 300, seq: 3 },
      { type: "turnLeft", arg: 300, id: 3 },
    ],
    [
      { move: "d", ms: 300, seq: 4 },
      { type: "turnRight", arg: 300, id: 4 },
    ],
    [
      { move: "h", ms: 0, seq: 5 },
      { type: "alarm", id: 5 },
    ],
  ] as const)("translates the MQTT move %j", (move, expected) => {
    expect(moveToCommand(move)).toEqual(expected);
  });
});

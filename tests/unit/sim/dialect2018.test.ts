import { describe, expect, it } from "vitest";
import { encodeHello, parseHello } from "../../../shared/protocol/hello.js";
import { parseScene, type SonarSpec } from "../../../shared/scene.js";
import { frame2018, sonarFrame2018 } from "../../../sim/frames2018.js";
import { parseCommand } from "../../../sim/parseCommand.js";
import { World } from "../../../sim/World.js";

describe("the 2018 dialect: commands", () => {
  it("a move without arg runs until a collision; every motion may run alongside the other", () => {
    expect(parseCommand({ type: "moveForward" }, "2018")).toEqual({
      ok: true,
      value: { kind: "forward", ms: -1, concurrent: true },
    });
    expect(parseCommand({ type: "turnLeft", arg: 400 }, "2018")).toEqual({
      ok: true,
      value: { kind: "turnLeft", ms: 400, concurrent: true },
    });
    expect(parseCommand({ type: "alarm", arg: 0 }, "2018")).toEqual({ ok: true, value: { kind: "halt" } });
    // the modern dialect keeps asking for the duration, and bad args stay refused in both
    expect(parseCommand({ type: "moveForward" })).toEqual({
      ok: false,
      error: "moveForward: arg: is required",
    });
    expect(parseCommand({ type: "moveBackward", arg: "far" }, "2018")).toEqual({
      ok: false,
      error: "moveBackward: arg: must be a number (ms, < 0 for until a collision)",
    });
  });

  it("hello: the exact frame, and what is wrong with a bad one", () => {
    expect(encodeHello()).toBe(';{"type":"hello","arg":{"protocol":"ddr-cleaner","version":1}};\n');
    expect(parseHello({ type: "hello", arg: { protocol: "ddr", version: 1 } })).toEqual({
      ok: false,
      error: 'hello: arg.protocol: must be "ddr-cleaner"',
    });
    expect(parseHello({ type: "hello" })).toEqual({ ok: false, error: "hello: arg: is required" });
  });
});

describe("the 2018 dialect: frames", () => {
  const spec = (facing: SonarSpec["facing"], legacyName?: string): SonarSpec => ({
    name: "sonar1",
    x: 0,
    y: 0,
    facing,
    ...(legacyName ? { legacyName } : {}),
  });

  it.each([
    ["s", 2, -5, "y"], // the sonar above the robot: sonar − robot < 0
    ["n", 2, 5, "y"],
    ["e", 1.37, -3, "x"], // −3.425 truncated toward 0
    ["w", 4.3, 10, "x"],
    ["s", 0.3, 0, "y"], // −0.75 truncates to 0, not −0
  ] as const)("facing %s, %s tiles → %s world units on %s", (facing, tiles, units, axis) => {
    const f = sonarFrame2018(spec(facing), tiles);
    expect(f).toEqual({ type: "sonar-activated", arg: { sonarName: "sonar1", distance: units, axis } });
    expect(Object.is((f.arg as { distance: number }).distance, -0)).toBe(false);
  });

  it("names a sonar as its 2018 scene did; collisions carry only the name; move ends are not 2018 events", () => {
    expect(sonarFrame2018(spec("w", "sonar-1"), 1).arg).toMatchObject({ sonarName: "sonar-1" });
    const at = 0;
    expect(
      frame2018({ type: "collision", at, objectName: "wallUp", id: 4, kind: "forward", elapsedMs: 120 }),
    ).toEqual({ type: "collision", arg: { objectName: "wallUp" } });
    expect(frame2018({ type: "moveDone", at, kind: "forward", elapsedMs: 300 })).toBeNull();
    expect(frame2018({ type: "sonar", at, name: "sonar1", distance: 1, axis: "y" })).toBeNull();
  });
});

describe("the 2018 dialect: a turn while moving (World)", () => {
  const scene = parseScene({
    name: "open",
    room: { cols: 8, rows: 8 },
    robot: { col: 2, row: 5, facing: "n" },
  });

  it("the move goes on in the old facing during the turn, then in the new one, for the rest of its time", () => {
    const w = new World(scene);
    w.command({ kind: "forward", ms: 1000, concurrent: true }, 0);
    w.command({ kind: "turnRight", ms: 300, concurrent: true }, 250);
    const events = w.advanceTo(2000);
    // 0.55 s north (1.1 tiles), then 0.45 s east (0.9 tiles)
    expect(w.pose()).toMatchObject({ x: 3.4, y: 4.4, facing: "e" });
    expect(events.filter((e) => e.type === "moveDone").map((e) => [e.kind, e.at, e.elapsedMs])).toEqual([
      ["turnRight", 550, 300],
      ["forward", 1000, 1000],
    ]);
  });

  it("a move sent during a turn starts at once in the old facing; a halt stops both", () => {
    const w = new World(scene);
    w.command({ kind: "turnLeft", ms: 400, concurrent: true }, 0);
    w.command({ kind: "backward", ms: -1, concurrent: true }, 100);
    w.command({ kind: "halt" }, 300);
    const events = w.advanceTo(1000);
    expect(w.pose()).toMatchObject({ x: 2.5, y: 5.9, facing: "w" }); // 0.2 s backward (south); turn ≥ half done
    expect(events.filter((e) => e.type === "moveDone").map((e) => [e.kind, e.interrupted])).toEqual([
      ["backward", "halt"],
      ["turnLeft", "halt"],
      ["halt", undefined],
    ]);
    expect(w.isMoving()).toBe(false);
  });

  it("without `concurrent` (the modern dialect) the same turn is ignored", () => {
    const w = new World(scene);
    w.command({ kind: "forward", ms: 1000 }, 0);
    w.command({ kind: "turnRight", ms: 300 }, 250);
    expect(w.advanceTo(300).find((e) => e.type === "ignored")).toMatchObject({ kind: "turnRight" });
  });
});

import { VirtualClock } from "../../../../shared/clock.js";
import type { RunFile, TimelineEntry } from "../../../../shared/runFile.js";
import { parseScene } from "../../../../shared/scene.js";
import { SimTape } from "../../../../server/replay/SimTape.js";
import { SimRunner } from "../../../../sim/SimRunner.js";
import { World } from "../../../../sim/World.js";
import { fileOfCut } from "../../server/replay/fileOfCut.js";

/** A timeline entry without its time (noted at the tape's time now). */
type Untimed = TimelineEntry extends infer E ? (E extends TimelineEntry ? Omit<E, "t"> : never) : never;

export const scene = parseScene({
  name: "replay-unit",
  room: { cols: 6, rows: 6 },
  robot: { col: 0, row: 0, facing: "s" },
  staticObstacles: [{ name: "box", x: 0, y: 3, w: 1, h: 1 }],
});

/**
 * A real recording, made the way the recorder makes one (a SimTape on a SimRunner on a virtual clock): START
 * at 500 ms, a 1 s move south, a move until it bumps into the box, a turn, STOP; the cleaner's belief noted
 * along (an obstacle learnt, a tile to re-check, re-checked). `carryBack` adds a carry-back and one more move.
 */
export function recordedRun(opts: { carryBack?: boolean } = {}): RunFile {
  const clock = new VirtualClock(0);
  const runner = new SimRunner({ world: new World(scene), clock, tickMs: 50 });
  const tape = new SimTape(runner);
  tape.start();
  runner.start();
  clock.advance(500);
  tape.hold();
  const note = (entry: Untimed) => tape.note({ ...entry, t: tape.now() });
  const belief = (cells: Array<[number, number, string]>, phase: "cleaning" | "stopped" = "cleaning") =>
    note({ type: "cleaner", phase, progress: 0.25, pose: { col: 0, row: 1, facing: "s" }, cells });
  const startT = tape.now();
  note({ type: "start", user: "alice" });
  belief([[0, 0, "1"]]);
  runner.command({ kind: "forward", ms: 1000, id: 1 });
  clock.advance(1500);
  belief([
    [1, 0, "1"],
    [2, 1, "t"],
  ]);
  runner.command({ kind: "forward", ms: -1, id: 2 });
  clock.advance(3000);
  belief([
    [3, 0, "x"],
    [2, 1, "0"],
  ]);
  runner.command({ kind: "turnLeft", ms: 500, id: 3 });
  clock.advance(1000);
  if (opts.carryBack) {
    runner.carryBack();
    clock.advance(200);
    runner.command({ kind: "forward", ms: 500, id: 4 });
    clock.advance(1000);
  }
  note({ type: "stop", user: "alice" });
  belief([], "stopped");
  const cut = tape.cut();
  if (!cut) throw new Error("the tape has no base");
  return fileOfCut(cut, { startT, endT: tape.now(), reason: "user" });
}

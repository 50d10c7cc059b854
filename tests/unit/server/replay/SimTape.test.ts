import { describe, expect, it } from "vitest";
import { VirtualClock } from "../../../../shared/clock.js";
import { parseScene } from "../../../../shared/scene.js";
import type { RunFile } from "../../../../shared/runFile.js";
import { SimTape } from "../../../../server/replay/SimTape.js";
import { replayRun } from "../../../../sim/RunReplayer.js";
import { SimRunner } from "../../../../sim/SimRunner.js";
import type { WorldCommand } from "../../../../sim/simTypes.js";
import { World } from "../../../../sim/World.js";
import { fileOfCut } from "./fileOfCut.js";

const scene = parseScene({
  name: "tape",
  room: { cols: 8, rows: 8 },
  robot: { col: 0, row: 0, facing: "s" },
  staticObstacles: [{ name: "table", x: 3, y: 2, w: 2, h: 1 }],
  movingObstacles: [
    {
      name: "cat",
      w: 0.8,
      h: 0.8,
      speed: 0.7,
      path: [
        { x: 1, y: 5 },
        { x: 6, y: 5 },
      ],
    },
  ],
});

/** A small deterministic PRNG (mulberry32): the same "random" driver every run. */
function prng(seed: number): () => number {
  let a = seed;
  return () => {
    a = (a + 0x6d2b79f5) | 0;
    let t = Math.imul(a ^ (a >>> 15), 1 | a);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/**
 * A runner on a clock whose ticks fall off the physics step (37 ms, like a real clock's), driven by a random
 * client: moves of random lengths, moves until collision, halts in the middle, turns, carry-backs, at random
 * times. The tape must hold every input that mattered.
 */
function drive(seed: number, steps: number): { file: RunFile; runner: SimRunner } {
  const clock = new VirtualClock(0);
  const runner = new SimRunner({ world: new World(scene), clock, tickMs: 37 });
  const tape = new SimTape(runner);
  tape.start();
  runner.start();
  const random = prng(seed);
  const kinds: WorldCommand["kind"][] = ["forward", "forward", "backward", "turnLeft", "turnRight", "halt"];
  let id = 0;
  clock.advance(500);
  tape.hold();
  const startT = runner.simTime();
  for (let i = 0; i < steps; i++) {
    const kind = kinds[Math.floor(random() * kinds.length)] ?? "halt";
    const r = random();
    if (r < 0.05) runner.carryBack();
    else if (kind === "halt") runner.command({ kind, id: ++id });
    else if (kind === "forward" && r < 0.2) runner.command({ kind, ms: -1, id: ++id });
    else runner.command({ kind, ms: Math.round(100 + random() * 700), id: ++id });
    clock.advance(Math.round(random() * 900) + 0.25);
  }
  const cut = tape.cut();
  if (!cut) throw new Error("no base");
  const file: RunFile = fileOfCut(cut, { startT, endT: runner.simTime(), reason: null });
  runner.stop();
  tape.stop();
  return { file, runner };
}

describe("SimTape + replayRun", () => {
  it.each([1, 2, 3, 4, 5, 6, 7, 8])("re-simulates a randomly driven sim exactly (seed %i)", (seed) => {
    const { file, runner } = drive(seed, 120);
    expect(file.timeline.some((e) => e.type === "advance" && e.t % 10 !== 0)).toBe(true);
    const replay = replayRun(JSON.parse(JSON.stringify(file)) as RunFile);
    expect(replay.divergence).toBeNull();
    expect(replay.got.visitedGrid).toEqual(runner.world.visitedGrid());
    expect(replay.got.bumps).toBeGreaterThan(0);
  });

  it("without its off-step check points, the same commands give another run", () => {
    const diverged = [1, 2, 3, 4, 5, 6, 7, 8].filter((seed) => {
      const { file } = drive(seed, 120);
      return !replayRun({ ...file, timeline: file.timeline.filter((e) => e.type !== "advance") }).ok;
    });
    // the ticks' check points are part of the run: dropping them changes some collisions or sonar reports
    expect(diverged.length).toBeGreaterThan(0);
  });

  it("between runs keeps only what came after the last command at rest", () => {
    const clock = new VirtualClock(0);
    const runner = new SimRunner({ world: new World(scene), clock, tickMs: 50 });
    const tape = new SimTape(runner);
    tape.start();
    runner.start();
    for (let i = 0; i < 50; i++) {
      runner.command({ kind: i % 2 ? "forward" : "backward", ms: 300, id: i });
      clock.advance(400);
    }
    const cut = tape.cut();
    expect(cut?.timeline.filter((e) => e.type === "command")).toHaveLength(1);
    expect(cut?.world.base.t).toBe(49 * 400);
    runner.stop();
  });

  it("a run held on a world at rest begins there, not at the run before it", () => {
    const clock = new VirtualClock(0);
    const runner = new SimRunner({ world: new World(scene), clock, tickMs: 50 });
    const tape = new SimTape(runner);
    tape.start();
    runner.start();
    const run = (first: number) => {
      expect(tape.hold()).toBe(true);
      for (let i = first; i < first + 5; i++) {
        runner.command({ kind: i % 2 ? "forward" : "backward", ms: 300, id: i });
        clock.advance(400);
      }
      const cut = tape.cut();
      tape.release();
      return cut;
    };
    run(0);
    clock.advance(1000);
    const heldAt = runner.simTime();
    const second = run(5);
    // the runs give their commands while held, so before, nothing moved the base on: the second cut held both
    expect(second?.world.base.t).toBe(heldAt);
    expect(
      second?.timeline.filter((e) => e.type === "command").map((e) => e.type === "command" && e.cmd.id),
    ).toEqual([5, 6, 7, 8, 9]);
    runner.stop();
  });
});

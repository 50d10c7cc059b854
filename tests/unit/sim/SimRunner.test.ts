import { describe, expect, it, vi } from "vitest";
import { VirtualClock } from "../../../shared/clock.js";
import type { SimSnapshot } from "../../../shared/state.js";
import { SimRunner } from "../../../sim/SimRunner.js";
import type { SimEvent } from "../../../sim/simTypes.js";
import { World } from "../../../sim/World.js";
import { ballBetween, testScene } from "./simTestScenes.js";

function setup(extra: Record<string, unknown> = {}, clockStart = 1_000_000) {
  const clock = new VirtualClock(clockStart);
  const runner = new SimRunner({ world: new World(testScene(extra)), clock });
  const events: Array<SimEvent & { heardAt: number }> = [];
  const snapshots: SimSnapshot[] = [];
  runner.onEvent((e) => events.push({ ...e, heardAt: clock.now() - clockStart }));
  runner.onSnapshot((s) => snapshots.push(s));
  return { clock, runner, events, snapshots };
}

describe("SimRunner", () => {
  it("counts sim time from start() on the injected clock", () => {
    const { clock, runner } = setup();
    clock.advance(5000);
    runner.start();
    expect(runner.simTime()).toBe(0);
    clock.advance(1234);
    expect(runner.simTime()).toBe(1234);
    runner.stop();
  });

  it("delivers move-done at the exact end of the move, not at the next tick", () => {
    const { clock, runner, events } = setup();
    runner.start();
    clock.advance(20);
    runner.command({ kind: "forward", ms: 333, id: 1 });
    clock.advance(1000);
    const done = events.find((e) => e.type === "moveDone");
    expect(done).toMatchObject({ at: 353, heardAt: 353, id: 1 });
    expect(runner.world.pose().y).toBeCloseTo(0.5 + 0.666, 9);
    runner.stop();
  });

  it("dispatches refusals before command() returns", () => {
    const { runner, events } = setup();
    runner.start();
    runner.command({ kind: "turnLeft", ms: 300, id: 1 });
    runner.command({ kind: "turnLeft", ms: 300, id: 2 });
    expect(events.map((e) => [e.type, "id" in e ? e.id : undefined])).toEqual([["ignored", 2]]);
    runner.stop();
  });

  it("snapshots every tick while the robot moves and once at rest, then stays quiet", () => {
    const { clock, runner, snapshots } = setup();
    runner.start();
    clock.advance(100); // two ticks: the first reports the initial state, the second sees nothing new
    expect(snapshots.map((s) => s.t)).toEqual([50]);
    runner.command({ kind: "forward", ms: 500 }); // at 100
    clock.advance(1000);
    const times = snapshots.map((s) => s.t);
    expect(times).toEqual([50, 100, 150, 200, 250, 300, 350, 400, 450, 500, 550, 600]);
    expect(snapshots.at(-1)?.robot).toMatchObject({ y: 1.5, moving: false });
    const atRest = snapshots.filter((s) => !s.robot.moving).map((s) => s.t);
    expect(atRest).toEqual([50, 600]);
    runner.stop();
  });

  it("snapshots every tick while a moving obstacle moves, with its position", () => {
    const ball = ballBetween({ x: 2, y: 2 }, { x: 6, y: 2 });
    const { clock, runner, snapshots } = setup({ movingObstacles: [ball] });
    runner.start();
    clock.advance(1000);
    expect(snapshots).toHaveLength(20);
    expect(snapshots.at(-1)?.moving).toEqual([{ name: "ball", x: 3, y: 2, w: 1, h: 1 }]);
    runner.stop();
  });

  it("snapshots when a static obstacle appears or vanishes", () => {
    const bag = { name: "bag", x: 3, y: 3, w: 1, h: 1, activeMs: [500, 800] };
    const { clock, runner, snapshots } = setup({ staticObstacles: [bag] });
    runner.start();
    clock.advance(2000);
    expect(snapshots.map((s) => [s.t, s.activeStatics])).toEqual([
      [50, []],
      [500, ["bag"]],
      [550, ["bag"]],
      [800, []],
      [850, []],
    ]);
    runner.stop();
  });

  it("tells active-tick listeners of the ticks a snapshot goes out in, and builds none nobody listens to", () => {
    const clock = new VirtualClock(0);
    const world = new World(testScene());
    const runner = new SimRunner({ world, clock });
    const built = vi.spyOn(world, "snapshot");
    const ticks: number[] = [];
    runner.onActiveTick(() => ticks.push(runner.simTime()));
    runner.start();
    clock.advance(100);
    runner.command({ kind: "forward", ms: 500 }); // at 100
    clock.advance(1000);
    // the same ticks as the snapshots of "snapshots every tick while the robot moves and once at rest"
    expect(ticks).toEqual([50, 100, 150, 200, 250, 300, 350, 400, 450, 500, 550, 600]);
    expect(built).not.toHaveBeenCalled();
    const snapshots: SimSnapshot[] = [];
    const off = runner.onSnapshot((s) => snapshots.push(s));
    runner.command({ kind: "turnLeft", ms: 300 }); // at 1100
    clock.advance(400);
    expect(snapshots.map((s) => s.t)).toEqual([1100, 1150, 1200, 1250, 1300, 1350, 1400]);
    expect(ticks.slice(12)).toEqual([1100, 1150, 1200, 1250, 1300, 1350, 1400]);
    off();
    built.mockClear();
    runner.command({ kind: "turnRight", ms: 300 }); // at 1500
    clock.advance(400);
    expect(built).not.toHaveBeenCalled();
    expect(ticks).toHaveLength(26);
    runner.stop();
  });

  it("stop() cancels every timer, the end-of-move one included, and a restart continues the sim time", () => {
    const { clock, runner, events } = setup();
    runner.start();
    runner.command({ kind: "forward", ms: 5000, id: 1 });
    expect(clock.pending()).toBe(2);
    clock.advance(100);
    runner.stop();
    expect(clock.pending()).toBe(0);
    expect(() => runner.command({ kind: "halt" })).toThrow(/not started/);
    clock.advance(10_000);
    expect(events.filter((e) => e.type === "moveDone")).toEqual([]);
    runner.start();
    expect(runner.simTime()).toBe(100);
    runner.stop();
  });

  it("keeps one failing listener from silencing the others", () => {
    const { clock, runner, events } = setup();
    runner.onEvent(() => {
      throw new Error("boom");
    });
    runner.start();
    runner.command({ kind: "forward", ms: 100, id: 1 });
    clock.advance(200);
    expect(events.some((e) => e.type === "moveDone")).toBe(true);
    runner.stop();
  });

  it("keeps the event order when a listener commands the runner from inside a callback", () => {
    const { clock, runner, events } = setup({ robot: { col: 2, row: 0, facing: "w" } });
    // The rest report at 1000 comes before moveDone#1 in the same batch; the refusal it provokes must not
    // overtake that moveDone.
    runner.onEvent((e) => {
      if (e.type !== "sonar" || e.at !== 1000) return;
      runner.command({ kind: "turnLeft", ms: 300, id: 9 });
      runner.command({ kind: "turnLeft", ms: 300, id: 10 });
    });
    runner.start();
    runner.command({ kind: "forward", ms: 1000, id: 1 });
    clock.advance(2000);
    expect(events.map((e) => e.type + ("id" in e && e.id !== undefined ? `#${e.id}` : ""))).toEqual([
      "sonar",
      "sonar",
      "moveDone#1",
      "ignored#10",
      "sonar",
      "moveDone#9",
    ]);
    runner.stop();
  });

  it("carryBack() halts the robot, puts it on the start pose, cancels its end-of-move timer and starts sim time over", () => {
    const { clock, runner, events, snapshots } = setup();
    runner.start();
    clock.advance(3000);
    runner.command({ kind: "forward", ms: 5000, id: 1 });
    clock.advance(1000);
    expect(clock.pending()).toBe(2);
    events.length = 0;
    snapshots.length = 0;
    runner.carryBack();
    // delivered before carryBack() returns: the halt where the robot was (sonar1 sees it come to rest down
    // its beam, the move's answer), then sonar1 seeing it at the start, and a snapshot
    expect(events.map((e) => [e.type, e.at])).toEqual([
      ["sonar", 4000],
      ["moveDone", 4000],
      ["moveDone", 4000],
      ["sonar", 0],
    ]);
    expect(snapshots).toEqual([
      expect.objectContaining({ t: 0, robot: { x: 0.5, y: 0.5, heading: 180, moving: false } }),
    ]);
    expect(clock.pending()).toBe(1); // the ticker only
    expect(runner.simTime()).toBe(0);
    clock.advance(10_000);
    expect(runner.simTime()).toBe(10_000);
    expect(events.filter((e) => e.type === "moveDone")).toHaveLength(2);
    expect(runner.world.pose()).toMatchObject({ col: 0, row: 0, facing: "s" });
    runner.command({ kind: "forward", ms: 500, id: 2 });
    clock.advance(1000);
    expect(events.at(-1)).toMatchObject({ type: "moveDone", id: 2, at: 10_500 });
    runner.stop();
  });

  it("carryBack() while stopped resets the world; the reports go out when the runner starts", () => {
    const { clock, runner, events } = setup();
    runner.start();
    runner.command({ kind: "forward", ms: 1000, id: 1 });
    clock.advance(2000);
    runner.stop();
    events.length = 0;
    runner.carryBack();
    expect(events).toEqual([]);
    expect(runner.simTime()).toBe(0);
    runner.start();
    clock.advance(50);
    expect(events).toEqual([
      expect.objectContaining({ type: "sonar", name: "sonar1", distance: 0.5, at: 0 }),
    ]);
    runner.stop();
  });

  it("loadScene() switches rooms at once, without a restart of the runner", () => {
    const { clock, runner, snapshots } = setup();
    runner.start();
    clock.advance(500);
    runner.loadScene(
      testScene({ name: "small", room: { cols: 4, rows: 3 }, robot: { col: 3, row: 2, facing: "w" } }),
    );
    expect(runner.world.scene.name).toBe("small");
    expect(snapshots.at(-1)).toMatchObject({ t: 0, robot: { x: 3.5, y: 2.5, heading: 270 } });
    expect(snapshots.at(-1)?.visited).toEqual(["0000", "0000", "0001"]);
    runner.command({ kind: "forward", ms: -1, id: 1 });
    clock.advance(5000);
    expect(runner.world.pose()).toMatchObject({ col: 0, row: 2 });
    runner.stop();
  });
});

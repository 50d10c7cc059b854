import { describe, expect, it } from "vitest";
import { ObstacleLedger } from "../../../../../../server/cleaner/planner/ObstacleLedger.js";
import { defaultStrategy } from "../../../../../../server/cleaner/planner/strategies/default.js";
import type {
  StrategyDecision,
  StrategyInput,
} from "../../../../../../server/cleaner/planner/strategies/GoalStrategy.js";
import { planLanes } from "../../../../../../server/cleaner/planner/strategies/lanePlan.js";
import { TileMap } from "../../../../../../server/cleaner/planner/TileMap.js";
import { nextToRobot } from "../../../../../../server/cleaner/planner/strategies/nextToRobot.js";
import type { Pose } from "../../../../../../shared/tiles.js";
import { replay } from "../bruteForce.js";
import { goalsInOrder, inputFor } from "./drive.js";

const strategy = defaultStrategy();

/**
 * The input of a first run (begun with no map: obstacles on the map were learnt) with the run's lanes planned
 * from (0,0) facing s (columns), not from where the robot is now.
 */
const columns = (input: StrategyInput): StrategyInput => ({
  ...input,
  memory: { ...input.memory, lanes: planLanes(input.room, { col: 0, row: 0, facing: "s" }), mapKnown: false },
});

/**
 * A ball seen to move on row 0 of a 10×2 room, met at tile `first` at 0 and at `then` 5 s later, 0.2 tiles
 * into each, both going `facing` (its index in FACINGS): its edge rolls on 0.4 tiles a second.
 */
const rollingBall = (first: number, then: number, facing: number): ObstacleLedger =>
  ObstacleLedger.empty(20, 10)
    .record(first, false, 0, "ball", { elapsedMs: 100, facing })
    .record(then, false, 5000, "ball", { elapsedMs: 100, facing })
    .sawMove("ball");

describe("default strategy", () => {
  it("keeps going straight along a lane while the tile ahead is 0, with no search", () => {
    // 3×2, lanes along the columns: facing s, (0,1) ahead
    const out = strategy.next(inputFor(TileMap.fromRows(["100", "000"]), { col: 0, row: 0, facing: "s" }));
    expect(out.decision).toEqual({
      kind: "goal",
      goal: { col: 0, row: 1 },
      path: { moves: ["w"], poses: [{ col: 0, row: 1, facing: "s" }], cost: 1 },
    });
  });

  it("does not run on across the lanes: at the end of a lane it turns into the next one", () => {
    // at (1,3) facing e after the step from lane 0 into lane 1: on up lane 1, not on into lane 2
    const map = TileMap.fromRows(["100", "100", "100", "110"]);
    const out = strategy.next(inputFor(map, { col: 1, row: 3, facing: "e" }));
    expect(out.decision).toMatchObject({
      kind: "goal",
      goal: { col: 1, row: 2 },
      path: { moves: ["a", "w"] },
    });
  });

  describe("across the lanes along an edge, where the lanes are 9 tiles long or more", () => {
    // 5 wide, lanes along the columns: lane 0 swept down to the wall, the robot stepped into lane 1
    const room = (rows: number): string[] => [...Array<string>(rows - 1).fill("10000"), "11000"];
    const near = (rows: string[], pose: Pose): StrategyDecision | null =>
      nextToRobot({
        map: TileMap.fromRows(rows),
        ledger: ObstacleLedger.empty(rows.length * 5, 5),
        pose,
        end: { col: 4, row: rows.length - 1 },
        alongLane: false,
        costs: strategy.costs,
        rechecks: strategy.rechecks,
      });

    it("runs on along the wall rather than turning into the next lane", () => {
      const out = strategy.next(
        columns(inputFor(TileMap.fromRows(room(9)), { col: 1, row: 8, facing: "e" })),
      );
      expect(out.decision).toMatchObject({ kind: "goal", goal: { col: 2, row: 8 }, path: { moves: ["w"] } });
    });

    it("runs on along a known obstacle on one side of both tiles, and not past its end", () => {
      // a box known at (1,5) and (2,5): from (1,4) facing e, (2,4) has it on its right too, (3,4) not
      const boxed = room(9).map((r, i) => (i === 5 ? "1xx00" : i === 4 ? "11000" : r));
      expect(near(boxed, { col: 1, row: 4, facing: "e" })).toMatchObject({
        kind: "goal",
        goal: { col: 2, row: 4 },
        path: { moves: ["w"] },
      });
      const past = boxed.map((r, i) => (i === 4 ? "11100" : r));
      expect(near(past, { col: 2, row: 4, facing: "e" })).toBeNull();
    });

    it("turns into the next lane where the lanes are shorter (8 tiles)", () => {
      expect(near(room(8), { col: 1, row: 7, facing: "e" })).toBeNull();
      const out = strategy.next(
        columns(inputFor(TileMap.fromRows(room(8)), { col: 1, row: 7, facing: "e" })),
      );
      expect(out.decision).toMatchObject({
        kind: "goal",
        goal: { col: 1, row: 6 },
        path: { moves: ["a", "w"] },
      });
    });
  });

  it("sweeps an empty room lane by lane, ending at the far side", () => {
    const map = TileMap.empty(3, 3).visit({ col: 0, row: 0 });
    const goals = goalsInOrder(strategy, inputFor(map, { col: 0, row: 0, facing: "s" }));
    expect(goals.map((g) => `${g.col},${g.row}`)).toEqual([
      "0,1",
      "0,2",
      "1,2",
      "1,1",
      "1,0",
      "2,0",
      "2,1",
      "2,2",
    ]);
  });

  it("picks the nearest 0 by path cost, turns and backward moves included", () => {
    // lanes along the rows. (0,0) is behind the robot: one backward move onto a tile not known to be free
    // (cost 2); (4,0) is three tiles ahead (cost 3)
    const out = strategy.next(
      inputFor(TileMap.fromRows(["01110", "11111"]), { col: 1, row: 0, facing: "e" }),
    );
    expect(out.decision).toMatchObject({
      kind: "goal",
      goal: { col: 0, row: 0 },
      path: { moves: ["s"], cost: 2 },
    });
    // backward over a cleaned tile costs what forward does: two tiles back (1 + 2) beat turning round (4)
    const back = strategy.next(
      inputFor(TileMap.fromRows(["00111", "11111"]), { col: 3, row: 0, facing: "e" }),
    );
    expect(back.decision).toMatchObject({
      kind: "goal",
      goal: { col: 1, row: 0 },
      path: { moves: ["s", "s"] },
    });
  });

  const pockets: Array<[string, string[]]> = [
    ["walled in by x", ["11x0", "11xx", "1111"]],
    ["behind a suspected obstacle still backing off", ["11t0", "11xx", "1111"]],
  ];
  it.each(pockets)("never aims at a 0 %s", (_name, rows) => {
    const map = TileMap.fromRows(rows);
    const ledger = ObstacleLedger.empty(map.size, map.cols).record(2, false, 0);
    const out = strategy.next({
      ...inputFor(map, { col: 0, row: 2, facing: "n" }, 100),
      memory: { ledger, gaveUp: false },
    });
    expect(out.decision.kind).not.toBe("goal");
  });

  it("cleans 0s before re-checking a p that is not on its way", () => {
    const map = TileMap.fromRows(["11111", "11111", "p1110", "11111"]);
    const goals = goalsInOrder(strategy, inputFor(map, { col: 3, row: 0, facing: "s" }));
    expect(goals).toEqual([
      { col: 4, row: 2 },
      { col: 0, row: 2 },
    ]);
  });

  it("re-checks a due suspect straight ahead at once: one move, no trip back later", () => {
    const map = TileMap.fromRows(["1000", "p000", "0000"]);
    const out = strategy.next(inputFor(map, { col: 0, row: 0, facing: "s" }));
    expect(out.decision).toMatchObject({ kind: "goal", goal: { col: 0, row: 1 }, path: { moves: ["w"] } });
  });

  it("turns t into p once its back-off is over, and aims at it", () => {
    const map = TileMap.fromRows(["1t1"]);
    const ledger = ObstacleLedger.empty(3).record(1, false, 0);
    const memory = { ledger, gaveUp: false };
    const early = strategy.next({ ...inputFor(map, { col: 0, row: 0, facing: "s" }, 500), memory });
    expect(early.decision).toEqual({ kind: "wait", until: 1000 });
    const due = strategy.next({ ...inputFor(map, { col: 0, row: 0, facing: "s" }, 1000), memory });
    expect(due.map.toRows()).toEqual(["1p1"]);
    expect(due.decision).toMatchObject({ kind: "goal", goal: { col: 1, row: 0 } });
  });

  it("waits in place for a tile it faces rather than driving away to re-check another", () => {
    // the p at (4,0) could be re-checked now, round by the lower row; the t ahead is due at 3000
    const map = TileMap.fromRows(["1t11p", "11111"]);
    const ledger = ObstacleLedger.empty(10, 5).record(1, true, 0).record(1, true, 1000).record(4, false, 0);
    const out = strategy.next({
      ...inputFor(map, { col: 0, row: 0, facing: "e" }, 1500),
      memory: { ledger, gaveUp: false },
    });
    // bumped twice, once a failed recheck, the last time at 1000: due at 1000 + 1000 × 2
    expect(out.decision).toEqual({ kind: "wait", until: 3000 });
  });

  it("on a known map, waits where it stands for a moving object on the tour's next tile, not going round", () => {
    let map = TileMap.fromRows(["000000", "000000", "000000", "00000x"]);
    let pose = { col: 0, row: 0, facing: "s" } as const as StrategyInput["pose"];
    let memory: StrategyInput["memory"] = { ledger: ObstacleLedger.empty(24, 6), gaveUp: false };
    // follow the tour to its second forward move
    let forwards = 0;
    for (let k = 0; k < 40; k++) {
      const out = strategy.next({ ...inputFor(map, pose, 0), memory });
      if (out.decision.kind !== "goal") throw new Error(`the tour stopped: ${out.decision.kind}`);
      const move = out.decision.path.moves[0];
      if (move === "w" && ++forwards === 2) break;
      ({ map, memory } = out);
      pose = out.decision.path.poses[0] as StrategyInput["pose"];
      map = map.visit(pose);
    }
    expect(memory.tour?.how).toBe("followed");
    // the ball is bumped on the tile ahead (rolling: it was seen to move)
    const { dc, dr } = {
      n: { dc: 0, dr: -1 },
      e: { dc: 1, dr: 0 },
      s: { dc: 0, dr: 1 },
      w: { dc: -1, dr: 0 },
    }[pose.facing];
    const ahead = { col: pose.col + dc, row: pose.row + dr };
    const ledger = memory.ledger.record(map.index(ahead), false, 2000, "ball").sawMove("ball");
    // the tour decides, not the lanes of the goal-by-goal rules: the robot waits even facing across them
    const across = pose.facing === "e" || pose.facing === "w" ? "col" : "row";
    const lanes = {
      ...(memory.lanes as NonNullable<StrategyInput["memory"]["lanes"]>),
      axis: across,
    } as const;
    const at = { ...inputFor(map.suspect(ahead), pose, 2100), memory: { ...memory, ledger, lanes } };
    expect(strategy.next(at).decision).toEqual({ kind: "wait", until: 3000 });
  });

  it("waits before driving into the way of a moving object rolling on ahead in the lane", () => {
    // a first run sweeping row 0 eastward (lanes along the rows); the ball met at (2,0) at 0 and at (4,0)
    // 5 s later from the west, its edge 0.4 tiles a second on: (1,0) is clean, the robot on (3,0) after it
    const map = TileMap.fromRows(["1110000000", "0000000000"]);
    const ledger = rollingBall(2, 4, 1);
    const input = inputFor(map.visit({ col: 3, row: 0 }), { col: 3, row: 0, facing: "e" }, 5600);
    const lanes = planLanes(input.room, { col: 0, row: 0, facing: "e" });
    const out = strategy.next({ ...input, memory: { ledger, gaveUp: false, lanes, mapKnown: false } });
    // (4,0) is clear once the edge (4.2 at 5 s) is past 5: at 5000 + 0.8 / 0.0004 = 7000
    expect(lanes.axis).toBe("row");
    expect(out.decision).toEqual({ kind: "wait", until: 7000 });
  });

  it("waits for a moving object met backing into it, and backs in once it has rolled on", () => {
    // backing west along row 0 (facing e) behind a ball rolling west: met at (7,0) at 0 and at (5,0) 5 s
    // later, going backward, its edge 0.4 tiles a second on; the robot is back on (6,0)
    const map = TileMap.fromRows(["00000t1111", "0000000000"]);
    const ledger = rollingBall(7, 5, 3);
    const memory = { ledger, gaveUp: false, mapKnown: false };
    const pose = { col: 6, row: 0, facing: "e" } as const;
    // its recheck: the moving object's back-off (1 s), waited for where the robot stands, not driven round
    const before = strategy.next({ ...inputFor(map, pose, 5600), memory });
    expect(before.decision).toEqual({ kind: "wait", until: 6000 });
    // then the tile is due, but the ball is still in it: (5,0) is clear once the edge (-5.8 at 5 s) is past -5
    const due = strategy.next({ ...inputFor(map, pose, 6000), memory });
    expect(due.decision).toEqual({ kind: "wait", until: 7000 });
    const after = strategy.next({ ...inputFor(map, pose, 7000), memory });
    expect(after.decision).toMatchObject({ kind: "goal", goal: { col: 5, row: 0 }, path: { moves: ["s"] } });
  });

  it("waits in place for the recheck of an object it has just met, even with floor left to clean", () => {
    const map = TileMap.fromRows(["1t00", "0000"]);
    const ledger = ObstacleLedger.empty(8, 4).record(1, false, 500, "chair", { aligned: true, facing: 1 });
    const out = strategy.next({
      ...inputFor(map, { col: 0, row: 0, facing: "e" }, 600),
      memory: { ledger, gaveUp: false },
    });
    // on the grid, met at one place: one recheck, 20 s after it was met
    expect(out.decision).toEqual({ kind: "wait", until: 500 + 20_000 });
    // a moving object's tile is waited for in the lane (its back-off: time, not a way round) …
    const moving = ledger.withObject(0, { moving: true });
    const inLane = strategy.next({
      ...inputFor(map, { col: 0, row: 0, facing: "e" }, 600),
      memory: { ledger: moving, gaveUp: false },
    });
    expect(inLane.decision).toEqual({ kind: "wait", until: 1500 });
    // … and across it on a first run: the robot bumped into it there, and a goal beside it meets the ball
    // again further on its way (cleaning on cost 129 more moves over the 100 generated ball rooms)
    const across = TileMap.fromRows(["1000", "t000", "0000"]);
    const ball = ObstacleLedger.empty(12, 4).record(4, false, 500, "ball").sawMove("ball");
    const on = strategy.next({
      ...inputFor(across, { col: 0, row: 0, facing: "s" }, 600),
      memory: { ledger: ball, gaveUp: false },
    });
    expect(on.decision).toEqual({ kind: "wait", until: 1500 });
  });

  it("looks at a way to the end-point right ahead, across the lanes, or right behind, backward", () => {
    // unreachable-end-6x6 half swept (columns): at (3,5) facing e after the lane change, (4,5) is next to
    // the end-point (5,5): one move tells whether that way is open
    const map = TileMap.fromRows(["111100", "111100", "111100", "111100", "111100", "111100"]);
    const ahead = strategy.next(columns(inputFor(map, { col: 3, row: 5, facing: "e" })));
    expect(ahead.decision).toMatchObject({ kind: "goal", goal: { col: 4, row: 5 }, path: { moves: ["w"] } });
    // later, at (5,3) facing n with (5,4) behind it, next to the end-point: backward
    const later = TileMap.fromRows(["111100", "111100", "111100", "111110", "1111t0", "1111x0"]);
    const behind = strategy.next(columns(inputFor(later, { col: 5, row: 3, facing: "n" })));
    expect(behind.decision).toMatchObject({ kind: "goal", goal: { col: 5, row: 4 }, path: { moves: ["s"] } });
  });

  it("re-checks a due suspect beside it with a turn, before it sweeps on", () => {
    const map = TileMap.fromRows(["1000", "1000", "1p00", "0000"]);
    const out = strategy.next(inputFor(map, { col: 0, row: 2, facing: "s" }));
    expect(out.decision).toMatchObject({
      kind: "goal",
      goal: { col: 1, row: 2 },
      path: { moves: ["a", "w"] },
    });
  });

  it("leaves the end-point itself for last: the run ends there anyway", () => {
    // 6×8 swept in columns up to the last one; at (5,6) facing e the end-point (5,7) and (5,5) are both a
    // turn and a move away: up the last column first, and the end-point on the way back down
    const rows = ["111110", "111110", "111110", "111110", "111110", "111110", "111111", "111110"];
    const input = columns(inputFor(TileMap.fromRows(rows), { col: 5, row: 6, facing: "e" }));
    const next = (s: typeof strategy) => s.next(input).decision;
    expect(next(strategy)).toMatchObject({ kind: "goal", goal: { col: 5, row: 5 } });
    expect(next(defaultStrategy({ endTilePenalty: 0 }))).toMatchObject({
      kind: "goal",
      goal: { col: 5, row: 7 },
    });
  });

  it("avoids the obstacles of a loaded map from the first move", () => {
    const map = TileMap.fromSaved(["0x00", "0x00", "0000"]).visit({ col: 0, row: 0 });
    const from = { col: 0, row: 0, facing: "s" as const };
    const goals = goalsInOrder(strategy, inputFor(map, from));
    expect(goals).toHaveLength(9);
    expect(goals).not.toContainEqual({ col: 1, row: 0 });
    expect(goals).not.toContainEqual({ col: 1, row: 1 });
  });

  it("is done when nothing reachable is left, ignoring an enclosed pocket", () => {
    const out = strategy.next(
      inputFor(TileMap.fromRows(["11x0", "1xx0", "11x0"]), { col: 0, row: 0, facing: "s" }),
    );
    expect(out.decision).toEqual({ kind: "done" });
  });

  it("cleans a 200×200 room with furniture", () => {
    const rows = Array.from({ length: 200 }, (_, r) =>
      Array.from({ length: 200 }, (_, c) => (r % 9 === 4 && c % 17 !== 8 ? "x" : "0")).join(""),
    );
    let map = TileMap.fromRows(rows).visit({ col: 0, row: 0 });
    let input = inputFor(map, { col: 0, row: 0, facing: "s" });
    // a few decisions from the start, one far into the room
    for (const pose of [input.pose, { col: 150, row: 120, facing: "w" as const }]) {
      input = { ...input, pose, map };
      const out = strategy.next(input);
      expect(out.decision.kind).toBe("goal");
      if (out.decision.kind === "goal") expect(replay(out.map, pose, out.decision.path)).toBeGreaterThan(0);
      map = out.map.visit(pose);
    }
    const cleaned = TileMap.fromRows(rows.map((r) => r.replace(/0/g, "1")));
    expect(strategy.next({ ...input, map: cleaned.recheckAll() }).decision).toEqual({ kind: "done" });
  });

  describe("a map that stops changing: the goal found is driven to its end", () => {
    // 6×3, two 0s left: (0,0) and (5,0). The end-point (5,2) is clean
    const map = TileMap.fromRows(["011110", "111111", "111111"]);
    // the guard's limit for this room: 3 decisions a tile and 30 (default.ts, STALL_PER_TILE)
    const limit = 3 * map.size + 30;
    const west = { col: 1, row: 1, facing: "w" } as const;
    const byTheOther = { col: 4, row: 1, facing: "n" } as const;
    const goalOf = (out: ReturnType<typeof strategy.next>) =>
      out.decision.kind === "goal" ? out.decision.goal : out.decision.kind;

    it("chooses afresh at every decision while the map keeps changing, or has not been the same for long", () => {
      const first = strategy.next(inputFor(map, west));
      expect(goalOf(first)).toEqual({ col: 0, row: 0 });
      expect(first.memory.stall).toEqual({ cells: map.cells, decisions: 0 });
      // one decision short of the limit: counted, nothing kept
      const before = { ...first.memory, stall: { cells: map.cells, decisions: limit - 2 } };
      const next = strategy.next({ ...inputFor(map, west), memory: before });
      expect(next.memory.stall?.decisions).toBe(limit - 1);
      expect(next.memory.target ?? null).toBeNull();
      // from beside the other 0, that one is the goal
      const there = strategy.next({ ...inputFor(map, byTheOther), memory: next.memory });
      expect(goalOf(there)).toEqual({ col: 5, row: 0 });
    });

    it("keeps the goal once the map has been the same for the limit's decisions, wherever the robot is next", () => {
      const at = { ...inputFor(map, west).memory, stall: { cells: map.cells, decisions: limit - 1 } };
      const kept = strategy.next({ ...inputFor(map, west), memory: at });
      expect(goalOf(kept)).toEqual({ col: 0, row: 0 });
      expect(kept.memory.target).toBe(map.index({ col: 0, row: 0 }));
      // the robot, wherever it went round to, drives to that goal, not to the 0 beside it
      const there = strategy.next({ ...inputFor(map, byTheOther), memory: kept.memory });
      expect(goalOf(there)).toEqual({ col: 0, row: 0 });
    });

    it("counts from 0 again when the map changes", () => {
      const other = TileMap.fromRows(["011100", "111111", "111111"]);
      const at = { ...inputFor(map, west).memory, stall: { cells: other.cells, decisions: limit + 5 } };
      const out = strategy.next({ ...inputFor(map, west), memory: at });
      expect(out.memory.stall).toEqual({ cells: map.cells, decisions: 0 });
      expect(out.memory.target ?? null).toBeNull();
    });
  });
});

import { describe, expect, it } from "vitest";
import type { Pose } from "../../../../../../shared/tiles.js";
import { nearest } from "../../../../../../server/cleaner/planner/nearest.js";
import { TileMap } from "../../../../../../server/cleaner/planner/TileMap.js";
import { defaultStrategy } from "../../../../../../server/cleaner/planner/strategies/default.js";
import { endgameGoal } from "../../../../../../server/cleaner/planner/strategies/endgameGoal.js";
import { Rollout } from "../../../../../../server/cleaner/planner/strategies/rollout.js";
import { parseScene } from "../../../../../../shared/scene.js";
import { runPlannerMicro } from "../../../../../bench/plannerMicro.js";
import { costs, inputFor, rulesAt } from "./drive.js";

describe("the endgame rollout", () => {
  // three 0s left: (0,0) in the far corner, (3,2) right behind the robot, (5,3) on the way to the end (6,3)
  const map = TileMap.fromRows(["0111x11", "x111111", "1x10111", "1111101"]);
  const pose: Pose = { col: 3, row: 3, facing: "s" };

  it("counts the moves the rules would still need, the same each time and on a fresh instance", () => {
    const { own, rules } = rulesAt(map, pose);
    const rollout = new Rollout();
    rollout.budget(1_000_000);
    const first = rollout.cost(map, pose, own, rules, Infinity);
    const spent = 1_000_000 - rollout.remaining;
    rollout.budget(1_000_000);
    expect(rollout.cost(map, pose, own, rules, Infinity)).toBe(first);
    expect(1_000_000 - rollout.remaining).toBe(spent);
    const fresh = new Rollout();
    fresh.budget(1_000_000);
    expect(fresh.cost(map, pose, own, rules, Infinity)).toBe(first);
    // the rules' goal is the 0 behind: one move back, then the far corner, then back to the end
    expect(own.moves).toEqual(["s"]);
    expect(first).toBe(26);
    // its believed map is its own: the map it was given is untouched
    expect(map.toRows()).toEqual(["0111x11", "x111111", "1x10111", "1111101"]);
  });

  it("remembers the rest from every state a rollout played to its end passed: met again, it costs no states", () => {
    const { own, rules } = rulesAt(map, pose);
    const rollout = new Rollout();
    const spent = (remember: boolean) => {
      rollout.budget(1_000_000);
      expect(rollout.cost(map, pose, own, rules, Infinity, remember)).toBe(26);
      return 1_000_000 - rollout.remaining;
    };
    const once = spent(false);
    expect(once).toBeGreaterThan(0);
    expect(spent(false)).toBe(once);
    expect(spent(true)).toBe(once);
    expect(spent(true)).toBe(0);
    // the next decision, on (3,2) once the 0 behind is cleaned: its rollout starts where this one's did
    const moved = TileMap.fromRows(["0111x11", "x111111", "1x11111", "1111101"]);
    const later = nearest(moved, { col: 3, row: 2, facing: "s" }, () => 0, costs);
    if (!later) throw new Error("no path");
    rollout.budget(1_000_000);
    expect(rollout.cost(moved, { col: 3, row: 2, facing: "s" }, later, rules, Infinity, true)).toBe(25);
    expect(1_000_000 - rollout.remaining).toBe(0);
  });

  it("stops at `limit` moves: a rollout longer than the best so far need not finish", () => {
    const { own, rules } = rulesAt(map, pose);
    const rollout = new Rollout();
    rollout.budget(1_000_000);
    expect(rollout.cost(map, pose, own, rules, 10)).toBe(10);
  });

  it("drives to another cell's goal when the rules' own costs more in all: the far corner first puts the other 0s on the way home", () => {
    const { score, own, rules } = rulesAt(map, pose);
    const rollout = new Rollout();
    const chosen = endgameGoal(map, pose, own, score, rules, rollout, { k: 4, budget: 1_000_000, margin: 3 });
    expect(chosen.path.poses.at(-1)).toMatchObject({ col: 0, row: 0 });
    expect(chosen.target).toBe(map.index({ col: 0, row: 0 }));
    rollout.budget(1_000_000);
    // 7 moves to the corner, then (3,2) and (5,3) on the way to the end: 18 moves against the rules' 26
    expect(rollout.cost(map, pose, chosen.path, rules, Infinity)).toBe(18);
    // a saving of 8 moves: taken over a margin of 7, not of 8 (the rollout's room is a guess)
    expect(
      endgameGoal(map, pose, own, score, rules, rollout, { k: 4, budget: 1_000_000, margin: 7 }).target,
    ).toBe(chosen.target);
    expect(
      endgameGoal(map, pose, own, score, rules, rollout, { k: 4, budget: 1_000_000, margin: 8 }),
    ).toEqual({
      path: own,
      target: null,
      lanes: null,
    });
    // the strategy drives there (a first run: the x tiles were learnt, not given)
    const input = inputFor(map, pose);
    const decision = defaultStrategy().next({
      ...input,
      memory: { ...input.memory, mapKnown: false },
    }).decision;
    expect(decision).toMatchObject({ kind: "goal", goal: { col: 0, row: 0 } });
  });

  it("once an object has been seen to move, takes another cell's goal only for a saving over 6 moves, not 3", () => {
    // the rules' goal (7,1) beyond the box, then the 0s far left and the way back to the end (7,3): 27 moves;
    // the left first, then (7,1) on the way to the end: 23
    const room = TileMap.fromRows(["11111111", "1111x110", "00011111", "00010111"]);
    const at: Pose = { col: 4, row: 0, facing: "e" };
    const { score, own, rules } = rulesAt(room, at);
    const rollout = new Rollout();
    const other = endgameGoal(room, at, own, score, rules, rollout, { k: 4, budget: 1_000_000, margin: 3 });
    expect(own.poses.at(-1)).toMatchObject({ col: 7, row: 1 });
    expect(other.path.poses.at(-1)).toMatchObject({ col: 2, row: 2 });
    rollout.budget(1_000_000);
    expect(rollout.cost(room, at, own, rules, Infinity)).toBe(27);
    expect(rollout.cost(room, at, other.path, rules, Infinity)).toBe(23);
    const input = inputFor(room, at);
    const first = { ...input.memory, mapKnown: false };
    const still = defaultStrategy().next({ ...input, memory: first }).decision;
    expect(still).toMatchObject({ kind: "goal", goal: { col: 2, row: 2 } });
    // a ball met earlier in the run: the rollout's guess of a room without it is less sure, the rules' goal stands
    const moved = defaultStrategy().next({
      ...input,
      memory: { ...first, ledger: first.ledger.sawMove("ball") },
    }).decision;
    expect(moved).toMatchObject({ kind: "goal", goal: { col: 7, row: 1 } });
  });

  it("sweeps lanes planned anew from where the robot stands when their rollout saves more than the margin and 2", () => {
    const room = TileMap.fromRows(["010111", "111100", "111001", "111110", "110010"]);
    const at: Pose = { col: 1, row: 3, facing: "w" };
    const { score, own, rules } = rulesAt(room, at);
    // the lanes planned at START from (0,0) facing s run along the rows; from (1,3) facing w, along the columns
    const {
      score: startScore,
      own: startGoal,
      rules: startRules,
    } = rulesAt(room, at, { col: 0, row: 0, facing: "s" });
    const start = startRules.lanes;
    const relanes = rules.lanes;
    expect([start.axis, relanes.axis]).toEqual(["row", "col"]);
    const rollout = new Rollout();
    rollout.budget(1_000_000);
    // the rules with the rows: (2,0) first, 34 moves in all; with the columns: (0,0) first, 28
    expect(startGoal.poses.at(-1)).toMatchObject({ col: 2, row: 0 });
    expect(rollout.cost(room, at, startGoal, startRules, Infinity)).toBe(34);
    expect(own.poses.at(-1)).toMatchObject({ col: 0, row: 0 });
    expect(rollout.cost(room, at, own, rules, Infinity)).toBe(28);
    const relane = () => ({ lanes: relanes, score });
    const choose = (margin: number) =>
      endgameGoal(
        room,
        at,
        startGoal,
        startScore,
        startRules,
        rollout,
        { k: 4, budget: 1_000_000, margin },
        relane,
      );
    expect(choose(3)).toEqual({ path: own, target: null, lanes: relanes });
    // a saving of 6 is not more than a margin of 4 and 2
    expect(choose(4).lanes).toBeNull();
    // the strategy drives there and keeps the columns for the rest of the run
    const input = inputFor(room, at);
    const out = defaultStrategy().next({
      ...input,
      memory: { ...input.memory, mapKnown: false, lanes: start },
    });
    expect(out.decision).toMatchObject({ kind: "goal", goal: { col: 0, row: 0 } });
    expect(out.memory.lanes?.axis).toBe("col");
  });

  it("plays the rules the run follows, the run along the walls included: in an empty room it counts the first run's moves", () => {
    // nothing to bump in an empty room, so the believed map is the truth: the rollout from the rules' first goal
    // must count what the first run does (109 moves in 10×9; 106 when it left out the edge rule, a route the
    // robot never drives)
    const empty = TileMap.fromRows(["1000000000", ...Array<string>(8).fill("0000000000")]);
    const start: Pose = { col: 0, row: 0, facing: "s" };
    const { own, rules } = rulesAt(empty, start);
    const rollout = new Rollout();
    rollout.budget(1_000_000);
    const scene = parseScene({
      name: "empty-10x9",
      room: { cols: 10, rows: 9, tileSize: 0.3 },
      robot: start,
      staticObstacles: [],
      movingObstacles: [],
    });
    const run = runPlannerMicro(scene, "default");
    expect(run.moves).toBe(109);
    expect(rollout.cost(empty, start, own, rules, Infinity)).toBe(run.moves);
  });

  it("counts its searches' states against a budget: run out, the cost is unknown and the rules' goal stands", () => {
    const { score, own, rules } = rulesAt(map, pose);
    const rollout = new Rollout();
    rollout.budget(1_000_000);
    rollout.cost(map, pose, own, rules, Infinity);
    const needs = 1_000_000 - rollout.remaining;
    expect(needs).toBeGreaterThan(10);
    rollout.budget(needs - 1);
    expect(rollout.cost(map, pose, own, rules, Infinity)).toBeNull();
    rollout.budget(needs);
    expect(rollout.cost(map, pose, own, rules, Infinity)).toBe(26);
    // the rules' own rollout fits, but not the other cells' search and rollout: nothing else is compared
    expect(endgameGoal(map, pose, own, score, rules, rollout, { k: 4, budget: needs, margin: 3 })).toEqual({
      path: own,
      target: null,
      lanes: null,
    });
    expect(
      endgameGoal(map, pose, own, score, rules, rollout, { k: 4, budget: needs - 1, margin: 3 }),
    ).toEqual({
      path: own,
      target: null,
      lanes: null,
    });
  });
});

import { describe, expect, it } from "vitest";
import { parseScene } from "../../../../../../shared/scene.js";
import type { Cell } from "../../../../../../shared/tiles.js";
import { ObstacleLedger } from "../../../../../../server/cleaner/planner/ObstacleLedger.js";
import { defaultStrategy } from "../../../../../../server/cleaner/planner/strategies/default.js";
import { nearest } from "../../../../../../server/cleaner/planner/nearest.js";
import { deferredTiles, farEndGrid } from "../../../../../../server/cleaner/planner/strategies/farEnd.js";
import { planLanes } from "../../../../../../server/cleaner/planner/strategies/lanePlan.js";
import type { Learnt } from "../../../../../../server/cleaner/planner/strategies/RecheckPolicy.js";
import { TileMap } from "../../../../../../server/cleaner/planner/TileMap.js";
import { runPlannerMicro } from "../../../../../bench/plannerMicro.js";
import { inputFor } from "./drive.js";

const strategy = defaultStrategy();
const EAST = "e" as const;

/**
 * A 4×8 room swept along its columns whose lanes 0 to 2 are clean, and an object met from lane 2 (facing
 * east, on the tile border: furniture on the grid, fixed at once when met at two places) at `bumps` of
 * column 3, at 1 s intervals.
 */
function metFromLane2(
  name: string,
  bumps: readonly Cell[],
  rows = ["1110", "1110", "1110", "1110", "1110", "1110", "1110", "1110"],
): Learnt {
  let out: Learnt = { map: TileMap.fromRows(rows), ledger: ObstacleLedger.empty(32, 4) };
  bumps.forEach((c, k) => {
    out = strategy.rechecks.bump(out.map, out.ledger, c, 1000 * k, {
      object: name,
      elapsedMs: 0,
      facing: EAST,
    });
  });
  return out;
}

/** The default strategy's next goal for a robot at (2,1) facing s on a first run over `learnt`. */
function nextGoal(learnt: Learnt): Cell | null {
  const input = inputFor(learnt.map, { col: 2, row: 1, facing: "s" }, 5000);
  const room = input.room;
  const out = strategy.next({
    ...input,
    memory: {
      ...input.memory,
      ledger: learnt.ledger,
      lanes: planLanes(room, { col: 0, row: 0, facing: "s" }),
      mapKnown: false,
    },
  });
  return out.decision.kind === "goal" ? out.decision.goal : null;
}

const index = (c: Cell): number => c.row * 4 + c.col;

describe("the far-end rule (long thin objects)", () => {
  it("defers the tile beyond a line of two bumps along the lanes, not the one as far again", () => {
    const { map, ledger } = metFromLane2("wall", [
      { col: 3, row: 0 },
      { col: 3, row: 1 },
    ]);
    const deferred = deferredTiles(map, ledger, "col");
    expect(deferred?.[index({ col: 3, row: 2 })]).toBe(1);
    expect(deferred?.[index({ col: 3, row: 3 })]).toBe(0);
    // a line across the lanes is met at their ends, where the robot turns anyway: 2 tell too little
    expect(deferredTiles(map, ledger, "row")).toBeNull();
  });

  it("defers beyond a line across the lanes once it is 4 tiles long", () => {
    // a 10×2 room swept along its columns, row 1 clean, row 0's tiles 0 to 3 bumped from below: each of them
    // is a lane's end
    let learnt: Learnt = {
      map: TileMap.fromRows(["0000000000", "1111111111"]),
      ledger: ObstacleLedger.empty(20, 10),
    };
    for (let col = 0; col < 4; col++) {
      learnt = strategy.rechecks.bump(learnt.map, learnt.ledger, { col, row: 0 }, 1000 * col, {
        object: "wall",
        elapsedMs: 0,
        facing: "n",
      });
      const deferred = deferredTiles(learnt.map, learnt.ledger, "col");
      // 1 to 3 tiles: nothing; 4: the next three (4, 5, 6), not the one as far again (7)
      if (col < 3) expect(deferred).toBeNull();
      else expect([4, 5, 6, 7].map((c) => deferred?.[c])).toEqual([1, 1, 1, 0]);
    }
  });

  it("probes a wall met twice at its far end first, and that bump fills in the tile between", () => {
    const learnt = metFromLane2("wall", [
      { col: 3, row: 0 },
      { col: 3, row: 1 },
    ]);
    expect(learnt.ledger.objects[0]?.fixed).toBe(true);
    // (3,2) is the nearer tile (w, turn, w); the rule sends the robot one tile on, to (3,3)
    expect(nextGoal(learnt)).toEqual({ col: 3, row: 3 });
    const after = strategy.rechecks.bump(learnt.map, learnt.ledger, { col: 3, row: 3 }, 6000, {
      object: "wall",
      elapsedMs: 0,
      facing: EAST,
    });
    expect(after.map.get({ col: 3, row: 2 })).toBe("x");
    expect(after.ledger.inferred(index({ col: 3, row: 2 }))).toBe(true);
    // the line is 4 long now: the next probe goes as far again, to the room's last row (3,7)
    const deferred = deferredTiles(after.map, after.ledger, "col");
    expect([4, 5, 6, 7].map((row) => deferred?.[index({ col: 3, row })])).toEqual([1, 1, 1, 0]);
  });

  it("leaves a small box alone: one bump tells nothing of its shape, no extra probe", () => {
    const learnt = metFromLane2("box", [{ col: 3, row: 0 }]);
    expect(deferredTiles(learnt.map, learnt.ledger, "col")).toBeNull();
    expect(nextGoal(learnt)).toEqual({ col: 3, row: 1 });
  });

  it("defers nothing where no bump beyond could fill the tile in, nor for an object seen to move", () => {
    // (3,3) is clean: the line of two ends at most at (3,2), which is tried as the next goal
    const rows = ["1110", "1110", "1110", "1111", "1110", "1110", "1110", "1110"];
    const short = metFromLane2(
      "wall",
      [
        { col: 3, row: 0 },
        { col: 3, row: 1 },
      ],
      rows,
    );
    expect(deferredTiles(short.map, short.ledger, "col")).toBeNull();
    expect(nextGoal(short)).toEqual({ col: 3, row: 2 });
    const moving = metFromLane2("ball", [
      { col: 3, row: 0 },
      { col: 3, row: 1 },
    ]);
    const seen = strategy.rechecks.sawMove(moving.map, moving.ledger, "ball");
    expect(deferredTiles(seen.map, seen.ledger, "col")).toBeNull();
  });
});

describe("the far-end rule on a first run (pure session and World)", () => {
  /** A first run in a `cols`×`rows` room with one object: every tile cleaned; how many of its tiles it bumped. */
  const tilesBumped = (cols: number, rows: number, box: { x: number; y: number; w: number; h: number }) => {
    const scene = parseScene({
      name: "one-object",
      room: { cols, rows, tileSize: 0.3 },
      robot: { col: 0, row: 0, facing: "s" },
      staticObstacles: [{ name: "wall", ...box }],
      movingObstacles: [],
    });
    const r = runPlannerMicro(scene, "default");
    expect(r.cells.cleaned).toBe(r.cells.reachable);
    return (r.bumpsByObject.wall ?? 0) - (r.rechecksByObject.wall ?? 0);
  };

  it("tries 4 of the 6 tiles of a wall beside the last lane, on the grid or a thin strip", () => {
    // tried tile by tile (the rule off) it was all of them, a turn, a bump and a turn back each. Lanes 8
    // long: no run along the room's walls across them (alongEdge.ts's EDGE_LANES)
    expect(tilesBumped(6, 8, { x: 5, y: 1, w: 1, h: 6 })).toBe(4);
    expect(tilesBumped(6, 8, { x: 5.3, y: 1, w: 0.2, h: 6 })).toBe(4);
  });

  it("tries only the two ends of a wall ten long beside the last lane, met from the runs along the room's walls", () => {
    // lanes 12 long: the robot runs along the bottom and the top wall across the lanes (nextToRobot), bumps
    // the wall's two ends, and the tiles between are filled in (fillBox); before those runs it tried 5
    expect(tilesBumped(6, 12, { x: 5, y: 1, w: 1, h: 10 })).toBe(2);
    expect(tilesBumped(6, 12, { x: 5.3, y: 1, w: 0.2, h: 10 })).toBe(2);
  });

  it("tries both tiles of a box two long, and no more", () => {
    expect(tilesBumped(6, 6, { x: 5, y: 2, w: 1, h: 2 })).toBe(2);
  });
});

describe("the far-end rule's crossings (farEndGrid)", () => {
  // a 5×10 room swept along its columns, lanes 0 to 2 clean, a wall on the grid in column 3 met from lane 2 at
  // rows 0 and 5 (fixed at once, the four tiles between filled in): a line of 6, whose next tiles (3,6) to
  // (3,8) are deferred; the goals are column 4's tiles, beyond the wall
  const rows = Array.from({ length: 10 }, () => "11100");
  /** `name` met from lane 2, facing east on the tile border, at column 3's `metAt` rows, 1 s apart */
  const met = (name: string, metAt: readonly number[]): Learnt => {
    let out: Learnt = { map: TileMap.fromRows(rows), ledger: ObstacleLedger.empty(50, 5) };
    for (const [k, row] of metAt.entries())
      out = strategy.rechecks.bump(out.map, out.ledger, { col: 3, row }, 1000 * k, {
        object: name,
        elapsedMs: 0,
        facing: EAST,
      });
    return out;
  };
  const learnt = met("wall", [0, 5]);
  const beyond = (i: number, g: number): number => (i % 5 === 4 ? g : Infinity);
  const from = { col: 2, row: 8, facing: EAST };
  const crosses = (poses: readonly Cell[] | undefined, col: number, row: number): boolean =>
    (poses ?? []).some((p) => p.col === col && p.row === row);

  it("makes a way across the next tile of a wall's line dearer: the robot goes round its likely end", () => {
    const { map, ledger } = learnt;
    expect(map.get({ col: 3, row: 3 })).toBe("x");
    expect(deferredTiles(map, ledger, "col", 6)?.[8 * 5 + 3]).toBe(1);
    // straight across (3,8), the next tile of the line: 2 moves, and a bump there when the wall goes on
    const plain = nearest(map, from, beyond, strategy.costs);
    expect(crosses(plain?.poses, 3, 8)).toBe(true);
    // with the crossing 4 dearer, round by (3,9), beyond the deferred tiles: 5 moves
    const round = nearest(map, from, beyond, strategy.costs, undefined, farEndGrid(map, ledger, "col"));
    expect(crosses(round?.poses, 3, 8)).toBe(false);
    expect(crosses(round?.poses, 3, 9)).toBe(true);
    expect(round?.cost).toBe(5);
  });

  it("makes a crossing nearer the line dearer still: the way round to the first tile tried wins", () => {
    const { map, ledger } = learnt;
    const grid = farEndGrid(map, ledger, "col");
    // (3,6), two tiles short of (3,9): 4 + 2 more, so 8 moves across against 7 round by (3,9)
    const at6 = { col: 2, row: 6, facing: EAST };
    expect(crosses(nearest(map, at6, beyond, strategy.costs)?.poses, 3, 6)).toBe(true);
    const round = nearest(map, at6, beyond, strategy.costs, undefined, grid);
    expect(crosses(round?.poses, 3, 6)).toBe(false);
    expect(crosses(round?.poses, 3, 9)).toBe(true);
    expect(round?.cost).toBe(7);
  });

  it("makes a crossing backward dearer too (a robot backing into the wall from the lane beside)", () => {
    const { map, ledger } = learnt;
    const facingAway = { col: 2, row: 8, facing: "w" as const };
    expect(crosses(nearest(map, facingAway, beyond, strategy.costs)?.poses, 3, 8)).toBe(true);
    const round = nearest(map, facingAway, beyond, strategy.costs, undefined, farEndGrid(map, ledger, "col"));
    expect(crosses(round?.poses, 3, 8)).toBe(false);
  });

  it("leaves the map as it is for lines shorter than a wall's (a box's face)", () => {
    const short = met("box", [0, 3]);
    expect(deferredTiles(short.map, short.ledger, "col")).not.toBeNull();
    expect(farEndGrid(short.map, short.ledger, "col")).toBe(short.map);
  });
});

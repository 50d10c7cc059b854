import { describe, expect, it } from "vitest";
import type { RoomInfo } from "../../../../../../shared/scene.js";
import type { Pose } from "../../../../../../shared/tiles.js";
import { planLanes } from "../../../../../../server/cleaner/planner/strategies/lanePlan.js";

const room = (cols: number, rows: number, robot: Pose, end = { col: cols - 1, row: rows - 1 }): RoomInfo => ({
  name: "r",
  cols,
  rows,
  start: { col: robot.col, row: robot.row },
  end,
  robot,
});

/** The segments of the plan in sweep order, as "lane:from-to" along the axis (c = column, r = row). */
function order(r: RoomInfo, pose: Pose): string[] {
  const plan = planLanes(r, pose);
  const seen = new Map<number, string[]>();
  for (let row = 0; row < r.rows; row++)
    for (let col = 0; col < r.cols; col++) {
      const k = plan.rank[row * r.cols + col] as number;
      const tile = plan.axis === "col" ? `c${col}:${row}` : `r${row}:${col}`;
      seen.set(k, [...(seen.get(k) ?? []), tile]);
    }
  return [...seen.keys()]
    .sort((a, b) => a - b)
    .map((k) => {
      const tiles = seen.get(k)!;
      const lane = tiles[0]!.split(":")[0];
      const at = tiles.map((t) => Number(t.split(":")[1]));
      return `${lane}:${Math.min(...at)}-${Math.max(...at)}`;
    });
}

describe("planLanes", () => {
  // [name, room, pose, axis, the first segments in sweep order]
  const table: Array<[string, RoomInfo, Pose, "col" | "row", string[]]> = [
    [
      "8×8 from a corner facing s: columns, from the robot's (a tie with rows goes to columns)",
      room(8, 8, { col: 0, row: 0, facing: "s" }),
      { col: 0, row: 0, facing: "s" },
      "col",
      ["c0:0-7", "c1:0-7", "c2:0-7"],
    ],
    [
      "8×8 facing e: rows",
      room(8, 8, { col: 0, row: 0, facing: "e" }),
      { col: 0, row: 0, facing: "e" },
      "row",
      ["r0:0-7", "r1:0-7"],
    ],
    [
      "10×7 facing s: 7 rows end at the bottom right, 10 columns at the top",
      room(10, 7, { col: 0, row: 0, facing: "s" }),
      { col: 0, row: 0, facing: "s" },
      "row",
      ["r0:0-9", "r1:0-9"],
    ],
    [
      "6×15: 6 long columns beat 15 short rows",
      room(6, 15, { col: 0, row: 0, facing: "s" }),
      { col: 0, row: 0, facing: "s" },
      "col",
      ["c0:0-14", "c1:0-14"],
    ],
    [
      "from the right edge the sweep goes right to left",
      room(7, 7, { col: 6, row: 0, facing: "s" }, { col: 0, row: 6 }),
      { col: 6, row: 0, facing: "s" },
      "col",
      ["c6:0-6", "c5:0-6", "c4:0-6"],
    ],
    [
      // the 2018 example room: the robot starts in the middle, the end-point is at the bottom right
      "from the middle: the robot's lane, then away from the end-point first",
      room(16, 16, { col: 8, row: 12, facing: "n" }),
      { col: 8, row: 12, facing: "n" },
      "col",
      ["c8:0-15", "c7:0-15", "c6:0-15"],
    ],
  ];
  it.each(table)("%s", (_name, r, pose, axis, first) => {
    expect(planLanes(r, pose).axis).toBe(axis);
    expect(order(r, pose).slice(0, first.length)).toEqual(first);
  });

  it("sweeps the side of a middle start that holds the end-point last", () => {
    const r = room(16, 16, { col: 8, row: 12, facing: "n" });
    const segments = order(r, r.robot);
    expect(segments).toHaveLength(16);
    expect(segments.slice(7, 10)).toEqual(["c1:0-15", "c0:0-15", "c9:0-15"]);
    expect(segments.at(-1)).toBe("c15:0-15");
    // the estimate: the robot's lane (12 up, 2 turns, 15 down), 8 lanes to the left, 9 tiles back across
    // the room, 7 lanes to the right ending at the end-point
    expect(planLanes(r, r.robot).cost).toBe(300);
  });

  it("splits the robot's lane where it stands when that is cheaper", () => {
    // a 3-column room from the middle of column 0: up to its top, down the rest of it, column 1 up and
    // column 2 down to the end-point (38 moves; the whole column first, from its bottom, would end at the
    // top of column 2: 46)
    const r = room(3, 9, { col: 0, row: 4, facing: "s" });
    expect(order(r, r.robot)).toEqual(["c0:0-4", "c0:5-8", "c1:0-8", "c2:0-8"]);
    expect(planLanes(r, r.robot).cost).toBe(38);
  });

  it("estimates the moves of the empty room's sweep, the way to the end-point included", () => {
    // 8 lanes of 7 moves, 7 lane changes of 3, then two turns and 7 moves down the last lane
    expect(planLanes(room(8, 8, { col: 0, row: 0, facing: "s" }), { col: 0, row: 0, facing: "s" }).cost).toBe(
      86,
    );
    // a second run starts where the first ended: the plan is from that pose, not the room's start
    const r = room(8, 8, { col: 0, row: 0, facing: "s" });
    expect(order(r, { col: 7, row: 7, facing: "e" })[0]).toBe("c7:0-7");
  });

  it("ranks every tile of the room", () => {
    const r = room(5, 3, { col: 2, row: 1, facing: "w" });
    const plan = planLanes(r, r.robot);
    expect(plan.rank).toHaveLength(15);
    expect(new Set(plan.rank).size).toBeGreaterThan(1);
  });
});

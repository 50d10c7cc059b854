import { describe, expect, it } from "vitest";
import { parseScene, type Scene } from "../../../../../shared/scene.js";
import { runPlannerMicro, type MoveKinds } from "../../../../bench/plannerMicro.js";
import { truthRows } from "../../../../bench/runGeneratedRoom.js";
import { generateBenchScene } from "../../../../bench/generatedBenchRooms.js";

/**
 * plannerMicro's account of where a run's moves go (`npm run bench:moves`, docs/performance.md "First runs:
 * where the moves go"): every move is put down to one kind, and the kinds tell what the recheck policy
 * and the session do with one box.
 */
function room(box: { x: number; y: number; w: number; h: number }): Scene {
  return parseScene({
    name: "one-box",
    room: { cols: 5, rows: 4, tileSize: 0.3 },
    robot: { col: 0, row: 0, facing: "s" },
    staticObstacles: [{ name: "box", ...box }],
    movingObstacles: [],
  });
}

const parts = (k: MoveKinds): number =>
  k.newTile + k.overCleaned + k.turn + k.firstBumpOfObject + k.firstBumpOfTile + k.recheck + k.backUp;

describe("where a run's moves go", () => {
  it("a box on the grid: met once, one recheck, no back-up, every tile entered new once", () => {
    const r = runPlannerMicro(room({ x: 2, y: 1, w: 1, h: 1 }), "default");
    expect(r.cells.cleaned).toBe(r.cells.reachable);
    expect(parts(r.moveKinds)).toBe(r.moves);
    expect(r.moveKinds.newTile).toBe(r.cells.reachable - 1);
    expect(r.moveKinds.firstBumpOfObject).toBe(1);
    expect(r.moveKinds.recheck).toBe(r.rechecksByObject.box ?? 0);
    expect(r.moveKinds.recheck).toBeLessThanOrEqual(1);
    // a box on the tile border stops the robot before it moves: nothing to back out of
    expect(r.moveKinds.backUp).toBe(0);
  });

  it("a box off the grid: three rechecks where it was met, and a back-up unless a move backward spares it", () => {
    const r = runPlannerMicro(room({ x: 2.3, y: 1.4, w: 0.5, h: 0.4 }), "default");
    expect(r.cells.cleaned).toBe(r.cells.reachable);
    expect(parts(r.moveKinds)).toBe(r.moves);
    expect(r.moveKinds.firstBumpOfObject).toBe(1);
    expect(r.moveKinds.recheck).toBe(3);
    expect(r.moveKinds.recheck).toBe(r.rechecksByObject.box);
    expect(r.moveKinds.backUp).toBeLessThanOrEqual(
      r.moveKinds.firstBumpOfObject + r.moveKinds.firstBumpOfTile,
    );
  });

  it("with the true map nothing is bumped, and the kinds still add up on a generated room", () => {
    const scene = generateBenchScene(3, false);
    const first = runPlannerMicro(scene, "default");
    const mapped = runPlannerMicro(scene, "default", Infinity, truthRows(scene));
    for (const r of [first, mapped]) {
      expect(parts(r.moveKinds)).toBe(r.moves);
      expect(r.moveKinds.newTile).toBe(r.cells.cleaned - 1);
      expect(r.moveKinds.afterLastNewTile).toBeLessThan(r.moves);
    }
    const { firstBumpOfObject, firstBumpOfTile, recheck, backUp } = mapped.moveKinds;
    expect(firstBumpOfObject + firstBumpOfTile + recheck + backUp).toBe(0);
    expect(first.moveKinds.firstBumpOfObject).toBeGreaterThan(0);
    expect(first.moveKinds.firstBumpOfObject).toBe(Object.keys(first.bumpsByObject).length);
  });
});

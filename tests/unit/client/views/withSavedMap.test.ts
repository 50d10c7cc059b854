import { describe, expect, it } from "vitest";
import type { SavedMap } from "../../../../shared/savedMap.js";
import type { RobotState } from "../../../../shared/state.js";
import { withSavedMap } from "../../../../client/src/views/withSavedMap.js";

const SAVED: SavedMap = { room: "r", cols: 3, rows: 2, cells: ["0x0", "000"] };
const base = {
  room: "r",
  phase: "idle",
  startedAt: null,
  map: ["000", "000"],
} as const satisfies Partial<RobotState>;
const st = (over: Partial<RobotState> = {}) => ({ ...base, ...over }) as unknown as RobotState;

describe("withSavedMap", () => {
  it("draws the saved map before the first START, when the cleaner knows nothing yet", () => {
    const out = withSavedMap(st(), SAVED);
    expect(out.saved).toBe(true);
    expect(out.state.map).toEqual(["0x0", "000"]);
  });

  it("keeps the cleaner's own map once it knows something, during or after a run", () => {
    expect(withSavedMap(st({ map: ["100", "000"] }), SAVED).saved).toBe(false);
    expect(withSavedMap(st({ phase: "cleaning" }), SAVED).saved).toBe(false);
    expect(withSavedMap(st({ phase: "idle", startedAt: 5 }), SAVED).saved).toBe(false);
  });

  it("ignores a map of another room or size, and a map without obstacles (nothing to show)", () => {
    expect(withSavedMap(st(), { ...SAVED, room: "other" }).saved).toBe(false);
    expect(withSavedMap(st(), { ...SAVED, cols: 2, cells: ["0x", "00"] }).saved).toBe(false);
    expect(withSavedMap(st(), { ...SAVED, cells: ["000", "000"] }).saved).toBe(false);
    expect(withSavedMap(st(), null)).toEqual({ state: st(), saved: false });
  });
});

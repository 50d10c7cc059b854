import { describe, expect, it } from "vitest";
import { TILE_LEGEND, tileColor } from "../../../../client/src/room/tileColors.js";
import { TILE_STATES } from "../../../../shared/tiles.js";

describe("tile colours", () => {
  it("the legend names every tile state once, each in its own colour", () => {
    expect(TILE_LEGEND.map((e) => e.state).sort()).toEqual([...TILE_STATES].sort());
    expect(new Set(TILE_LEGEND.map((e) => e.color)).size).toBe(TILE_LEGEND.length);
  });

  it("the floor uses the legend's colours; anything unknown is drawn as not cleaned", () => {
    for (const e of TILE_LEGEND) expect(tileColor(e.state)).toBe(e.color);
    expect(tileColor("?")).toBe(tileColor("0"));
  });
});

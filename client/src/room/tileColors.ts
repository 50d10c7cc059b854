import type { TileState } from "../../../shared/tiles.js";

/**
 * Colours of the cleaner's map states (report §2.2.1), used by the floor and by the legend, so the two can
 * never disagree.
 */
export const TILE_LEGEND: ReadonlyArray<{ state: TileState; color: string; label: string }> = [
  { state: "0", color: "#c8b08a", label: "not cleaned yet" },
  { state: "1", color: "#7fd3b8", label: "cleaned" },
  { state: "x", color: "#3b3f47", label: "obstacle" },
  { state: "t", color: "#ef7d3c", label: "obstacle just met (maybe mobile)" },
  { state: "p", color: "#f2cf3d", label: "possible obstacle, to re-check" },
];

const byState = new Map<string, string>(TILE_LEGEND.map((entry) => [entry.state, entry.color]));

/** The colour of one map character; anything unknown is drawn as not cleaned. */
export function tileColor(state: string): string {
  return byState.get(state) ?? "#c8b08a";
}

import { h } from "../dom.js";
import { TILE_LEGEND } from "../room/tileColors.js";

/** The marks TileMap2D draws over the tiles, in the colours it draws them with. */
const MARKS: ReadonlyArray<{ mark: string; className: string; label: string }> = [
  { mark: "S", className: "mark letter", label: "start point" },
  { mark: "E", className: "mark letter", label: "end point" },
  { mark: "", className: "mark robot", label: "the robot (white tip: where it faces)" },
  { mark: "", className: "mark plan", label: "where it goes next" },
];

/**
 * The 2D map's legend, in words: the tile colours from the same table the floor is coloured with (so the
 * two never disagree), then the marks drawn over them.
 */
export function renderLegend(list: HTMLElement): void {
  list.replaceChildren(
    ...TILE_LEGEND.map(({ color, label }) => {
      const swatch = h("span", { class: "swatch", "aria-hidden": "true" });
      swatch.style.background = color;
      return h("li", {}, swatch, label);
    }),
    ...MARKS.map(({ mark, className, label }) =>
      h("li", {}, h("span", { class: className, "aria-hidden": "true" }, mark), label),
    ),
  );
}

import { TILE_LEGEND } from "../room/tileColors.js";

/** Fill the map legend from the same table the floor is coloured with. */
export function renderLegend(list: HTMLElement): void {
  list.replaceChildren(
    ...TILE_LEGEND.map(({ state, color, label }) => {
      const item = document.createElement("li");
      const swatch = document.createElement("span");
      swatch.className = "swatch";
      swatch.style.background = color;
      swatch.setAttribute("aria-hidden", "true");
      const code = document.createElement("code");
      code.textContent = state;
      item.append(swatch, code, ` ${label}`);
      return item;
    }),
  );
}

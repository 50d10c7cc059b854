import { h } from "../dom.js";
import { ROOM_LEGEND } from "./roomPalette.js";

let legendIds = 0;

/**
 * The 3D room's legend: what the robot, the paths, the sonar beams and the rest are, in words, each with a
 * swatch in the colour the room draws it (roomPalette.ts). A panel beside the drawing (wide) or under it
 * (narrow), never over it, so it hides nothing; its button opens and closes it.
 */
export class RoomLegend {
  readonly panel: HTMLElement;
  readonly button: HTMLButtonElement;

  constructor(private readonly onToggle: (open: boolean) => void) {
    const id = `room3d-legend-${++legendIds}`;
    this.panel = h(
      "aside",
      { id, class: "room3d-legend", "aria-label": "What the 3D room shows", hidden: true },
      h(
        "ul",
        {},
        ...ROOM_LEGEND.map(({ color, shape, label }) => {
          const swatch = h("span", { class: `room3d-swatch room3d-swatch--${shape}`, "aria-hidden": "true" });
          swatch.style.setProperty("--swatch", color);
          return h("li", {}, swatch, label);
        }),
        h(
          "li",
          {},
          h("span", { class: "room3d-swatch room3d-swatch--tiles", "aria-hidden": "true" }),
          "floor: the map's colours",
        ),
      ),
    );
    this.button = h("button", { type: "button", class: "room3d-tool", "aria-controls": id }, "Legend");
    this.button.addEventListener("click", () => {
      this.setOpen(!this.open);
      this.onToggle(this.open);
    });
  }

  get open(): boolean {
    return this.panel.hidden === false;
  }

  /** Open or close without telling onToggle (which hears only the user's clicks). */
  setOpen(open: boolean): void {
    this.panel.hidden = !open;
    this.button.setAttribute("aria-expanded", String(open));
  }
}

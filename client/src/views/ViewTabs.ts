import { byId } from "../dom.js";

type Pane = "room" | "map";

/**
 * "3D room / Map": on a phone the two views share one place and a tap switches (the CSS shows only the
 * chosen one below 900 px); on a wide screen both show and the tabs are hidden. Arrow keys move between
 * the tabs, as a tab list does.
 */
export class ViewTabs {
  private readonly box: HTMLElement;
  private readonly tabs: Record<Pane, HTMLButtonElement>;
  private readonly abort = new AbortController();

  constructor(root: Document = document) {
    this.box = byId("tab-room", HTMLButtonElement, root).closest(".views") ?? root.body;
    this.tabs = {
      room: byId("tab-room", HTMLButtonElement, root),
      map: byId("tab-map", HTMLButtonElement, root),
    };
  }

  bind(): void {
    const { signal } = this.abort;
    for (const pane of ["room", "map"] as const) {
      this.tabs[pane].addEventListener("click", () => this.choose(pane), { signal });
      this.tabs[pane].addEventListener("keydown", (e) => this.onKey(e, pane), { signal });
    }
    this.choose("room");
  }

  unbind(): void {
    this.abort.abort();
  }

  private choose(pane: Pane): void {
    this.box.dataset.pane = pane;
    for (const p of ["room", "map"] as const) {
      const tab = this.tabs[p];
      tab.setAttribute("aria-selected", String(p === pane));
      tab.tabIndex = p === pane ? 0 : -1;
    }
  }

  private onKey(event: KeyboardEvent, from: Pane): void {
    if (event.key !== "ArrowLeft" && event.key !== "ArrowRight") return;
    event.preventDefault();
    const to: Pane = from === "room" ? "map" : "room";
    this.choose(to);
    this.tabs[to].focus();
  }
}

import type { Scene } from "../../../../shared/scene.js";
import { position, sameItem, type EditCommand, type ItemRef } from "./roomEditorModel.js";

const SVG = "http://www.w3.org/2000/svg";
/** room for the sonars on the walls around the floor, in tiles */
const MARGIN = 0.6;

function s<K extends keyof SVGElementTagNameMap>(
  tag: K,
  attrs: Record<string, string | number>,
  ...children: Array<SVGElement | string>
): SVGElementTagNameMap[K] {
  const el = document.createElementNS(SVG, tag);
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, String(v));
  el.append(...children);
  return el;
}

const refKey = (ref: ItemRef) => JSON.stringify(ref);
const ARROWS: Record<string, [number, number]> = {
  ArrowLeft: [-1, 0],
  ArrowRight: [1, 0],
  ArrowUp: [0, -1],
  ArrowDown: [0, 1],
};

/**
 * The editor's top view: the tile grid, the furniture, the moving obstacles with their paths as lines, the
 * robot's start tile and facing, the end tile and the two sonars, as SVG in tile units. Every item can be
 * dragged (snapped to tiles; Alt: free) and is a Tab stop: arrows move it, Shift+arrows resize it (Alt: by
 * a tenth), Delete removes it. It only draws and turns gestures into edit commands; the model does the rest.
 */
export class TopView {
  readonly element: SVGSVGElement;
  private gesture = 0;
  /** the scene shown, for drags to start from */
  private current: Scene | null = null;
  private drag: { ref: ItemRef; dx: number; dy: number; gesture: number; resize: boolean } | null = null;

  constructor(
    private readonly send: (cmd: EditCommand) => void,
    signal: AbortSignal,
  ) {
    this.element = s("svg", { class: "top-view", role: "group", "aria-label": "Top view of the room" });
    this.element.addEventListener("pointerdown", (e) => this.down(e), { signal });
    this.element.addEventListener("pointermove", (e) => this.move(e), { signal });
    for (const type of ["pointerup", "pointercancel"] as const)
      this.element.addEventListener(type, () => (this.drag = null), { signal });
    this.element.addEventListener("keydown", (e) => this.key(e), { signal });
    this.element.addEventListener(
      "focusin",
      (e) => {
        const ref = this.refOf(e.target);
        if (ref) this.send({ type: "select", ref });
      },
      { signal },
    );
  }

  /** Draw `scene`; keeps the keyboard focus on the selected item across the redraw. */
  show(scene: Scene, selected: ItemRef | null, wrong: ItemRef | null): void {
    this.current = scene;
    this.draw(scene, selected, wrong);
  }

  private draw(scene: Scene, selected: ItemRef | null, wrong: ItemRef | null): void {
    const hadFocus = this.element.contains(document.activeElement);
    const { cols, rows } = scene.room;
    this.element.setAttribute("viewBox", `${-MARGIN} ${-MARGIN} ${cols + 2 * MARGIN} ${rows + 2 * MARGIN}`);
    const grid: SVGElement[] = [s("rect", { class: "floor", x: 0, y: 0, width: cols, height: rows })];
    for (let c = 1; c < cols; c++) grid.push(s("line", { class: "grid", x1: c, y1: 0, x2: c, y2: rows }));
    for (let r = 1; r < rows; r++) grid.push(s("line", { class: "grid", x1: 0, y1: r, x2: cols, y2: r }));
    const items: SVGElement[] = [];
    const item = (ref: ItemRef, label: string, cls: string, ...shapes: SVGElement[]) => {
      const classes = [cls, sameItem(ref, selected) ? "selected" : "", sameItem(ref, wrong) ? "wrong" : ""];
      const g = s(
        "g",
        {
          class: `item ${classes.join(" ").trim()}`,
          tabindex: 0,
          role: "button",
          "aria-label": label,
          "data-ref": refKey(ref),
        },
        s("title", {}, label),
        ...shapes,
      );
      if (sameItem(ref, selected)) g.setAttribute("aria-pressed", "true");
      items.push(g);
      return g;
    };
    const handle = (ref: ItemRef, x: number, y: number) =>
      s("rect", {
        class: "resize-handle",
        x: x - 0.12,
        y: y - 0.12,
        width: 0.24,
        height: 0.24,
        "data-resize": refKey(ref),
      });
    const at = (x: number, y: number) => `at ${x}, ${y}`;

    item(
      { kind: "end" },
      `end-point tile ${scene.end.col}, ${scene.end.row}`,
      "end",
      s("rect", { x: scene.end.col + 0.06, y: scene.end.row + 0.06, width: 0.88, height: 0.88 }),
      s("text", { x: scene.end.col + 0.5, y: scene.end.row + 0.5 }, "E"),
    );
    scene.staticObstacles.forEach((o, index) => {
      const ref: ItemRef = { kind: "static", index };
      const timed = o.activeMs ? `, there from ${o.activeMs[0]} to ${o.activeMs[1]} ms` : "";
      item(
        ref,
        `furniture ${o.name}, ${at(o.x, o.y)}, ${o.w} × ${o.h}${timed}`,
        o.activeMs ? "furniture timed" : "furniture",
        s("rect", { x: o.x, y: o.y, width: o.w, height: o.h }),
        s("text", { x: o.x + o.w / 2, y: o.y + o.h / 2 }, o.name),
        ...(sameItem(ref, selected) ? [handle(ref, o.x + o.w, o.y + o.h)] : []),
      );
    });
    scene.movingObstacles.forEach((o, index) => {
      const ref: ItemRef = { kind: "moving", index };
      const centres = o.path.map((p) => `${p.x + o.w / 2},${p.y + o.h / 2}`).join(" ");
      const first = o.path[0] ?? { x: 0, y: 0 };
      items.push(s("polyline", { class: "path", points: centres }));
      item(
        ref,
        `moving obstacle ${o.name}, ${at(first.x, first.y)}, ${o.w} × ${o.h}, ${o.speed} tiles/s, ${o.path.length} waypoints`,
        "moving",
        s("rect", { x: first.x, y: first.y, width: o.w, height: o.h, rx: Math.min(o.w, o.h) / 2 }),
        s("text", { x: first.x + o.w / 2, y: first.y + o.h / 2 }, o.name),
        ...(sameItem(ref, selected) ? [handle(ref, first.x + o.w, first.y + o.h)] : []),
      );
      o.path.forEach((p, point) => {
        if (point === 0) return;
        item(
          { kind: "waypoint", index, point },
          `waypoint ${point + 1} of ${o.name}, ${at(p.x, p.y)}`,
          "waypoint",
          s("rect", { x: p.x, y: p.y, width: o.w, height: o.h, rx: Math.min(o.w, o.h) / 2 }),
          s("text", { x: p.x + o.w / 2, y: p.y + o.h / 2 }, String(point + 1)),
        );
      });
    });
    const { col, row, facing } = scene.robot;
    const turn = { n: 0, e: 90, s: 180, w: 270 }[facing];
    item(
      { kind: "robot" },
      `robot's start tile ${col}, ${row}, facing ${facing}`,
      "robot",
      s("circle", { cx: col + 0.5, cy: row + 0.5, r: 0.4 }),
      s("path", {
        d: "M 0 -0.32 L 0.2 0.05 L -0.2 0.05 Z",
        transform: `translate(${col + 0.5} ${row + 0.5}) rotate(${turn})`,
      }),
    );
    for (const sonar of scene.sonars) {
      const angle = { n: 0, e: 90, s: 180, w: 270 }[sonar.facing];
      item(
        { kind: "sonar", name: sonar.name },
        `${sonar.name === "sonar1" ? "start" : "end-point"} sonar ${sonar.name} ${at(sonar.x, sonar.y)}, looking ${sonar.facing}`,
        "sonar",
        s("path", {
          d: "M 0 0.28 L -0.22 -0.16 L 0.22 -0.16 Z",
          transform: `translate(${sonar.x} ${sonar.y}) rotate(${angle + 180})`,
        }),
      );
    }
    // the selected item on top, so a drag starts on what is highlighted
    const chosen = items.findIndex((g) => g.classList.contains("selected"));
    if (chosen >= 0) items.push(...items.splice(chosen, 1));
    this.element.replaceChildren(...grid, ...items);
    if (hadFocus && selected)
      this.element
        .querySelector<SVGGElement>(`[data-ref='${refKey(selected)}']`)
        ?.focus({ preventScroll: true });
  }

  private refOf(target: EventTarget | null): ItemRef | null {
    const el = target instanceof Element ? target.closest("[data-ref]") : null;
    const raw = el?.getAttribute("data-ref");
    return raw ? (JSON.parse(raw) as ItemRef) : null;
  }

  /** the pointer's place in tile units */
  private point(e: PointerEvent): { x: number; y: number } {
    const m = this.element.getScreenCTM();
    if (!m) return { x: 0, y: 0 };
    const p = new DOMPoint(e.clientX, e.clientY).matrixTransform(m.inverse());
    return { x: p.x, y: p.y };
  }

  private down(e: PointerEvent): void {
    if (e.button !== 0) return;
    const resize = e.target instanceof Element ? e.target.getAttribute("data-resize") : null;
    const ref = resize ? (JSON.parse(resize) as ItemRef) : this.refOf(e.target);
    if (!ref) return;
    e.preventDefault();
    // capture on the svg itself: the items are redrawn under the pointer while it moves
    this.element.setPointerCapture(e.pointerId);
    this.send({ type: "select", ref });
    this.element.querySelector<SVGGElement>(`[data-ref='${refKey(ref)}']`)?.focus({
      preventScroll: true,
    });
    const p = this.point(e);
    const at = this.scenePosition(ref);
    this.gesture++;
    this.drag = { ref, dx: p.x - at.x, dy: p.y - at.y, gesture: this.gesture, resize: resize !== null };
  }

  private move(e: PointerEvent): void {
    const drag = this.drag;
    if (!drag) return;
    const p = this.point(e);
    const { ref, gesture } = drag;
    const free = e.altKey;
    if (drag.resize) {
      const at = this.scenePosition(ref);
      this.send({ type: "resizeTo", ref, w: p.x - at.x, h: p.y - at.y, free, gesture });
    } else this.send({ type: "moveTo", ref, x: p.x - drag.dx, y: p.y - drag.dy, free, gesture });
  }

  /** where the item is now (the page keeps the scene; the view asks it through `position`) */
  private scenePosition(ref: ItemRef): { x: number; y: number } {
    return (this.current && position(this.current, ref)) ?? { x: 0, y: 0 };
  }

  private key(e: KeyboardEvent): void {
    const ref = this.refOf(e.target);
    if (!ref) return;
    const arrow = ARROWS[e.key];
    if (arrow) {
      e.preventDefault();
      const step = e.altKey ? 0.1 : ref.kind === "sonar" ? 0.5 : 1;
      const [dx, dy] = [arrow[0] * step, arrow[1] * step];
      // a held key is one undo step
      if (!e.repeat) this.gesture++;
      if (e.shiftKey) this.send({ type: "resizeBy", ref, dw: dx, dh: dy, gesture: this.gesture });
      else this.send({ type: "moveBy", ref, dx, dy, gesture: this.gesture });
    } else if (e.key === "Delete" || e.key === "Backspace") {
      e.preventDefault();
      this.send({ type: "remove", ref });
    }
  }
}

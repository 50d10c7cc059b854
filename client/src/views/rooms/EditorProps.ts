import type { Scene } from "../../../../shared/scene.js";
import type { Facing } from "../../../../shared/tiles.js";
import { h } from "../../dom.js";
import type { EditCommand, ItemRef } from "./roomEditorModel.js";

const FACINGS: Array<[Facing, string]> = [
  ["n", "north (up)"],
  ["e", "east (right)"],
  ["s", "south (down)"],
  ["w", "west (left)"],
];

/**
 * The fields of the item selected in the editor: name, place and size (fractions allowed), the time
 * window of a timed obstacle, the speed and waypoints of a moving one, the facing of the robot and of a
 * sonar. A field sends its edit when it is changed (Enter or leaving it), so typing is not many undo steps.
 */
export class EditorProps {
  readonly element = h("div", {
    id: "editor-props",
    class: "editor-props",
    role: "region",
    "aria-label": "Selected item",
  });

  constructor(
    private readonly send: (cmd: EditCommand) => void,
    private readonly signal: AbortSignal,
  ) {}

  show(scene: Scene, selected: ItemRef | null): void {
    const focused = this.element.contains(document.activeElement) ? document.activeElement?.id : undefined;
    this.element.replaceChildren(...this.fields(scene, selected));
    if (focused) document.getElementById(focused)?.focus();
  }

  private num(
    id: string,
    label: string,
    value: number,
    onChange: (v: number) => void,
    step = 0.1,
    min = 0,
  ): HTMLElement {
    const input = h("input", { id, type: "number", step, min, value });
    input.addEventListener(
      "change",
      () => {
        if (Number.isFinite(input.valueAsNumber)) onChange(input.valueAsNumber);
      },
      { signal: this.signal },
    );
    return h("div", { class: "field" }, h("label", { for: id }, label), input);
  }

  private text(id: string, label: string, value: string, onChange: (v: string) => void): HTMLElement {
    const input = h("input", { id, value, maxlength: 40 });
    input.addEventListener("change", () => onChange(input.value.trim()), { signal: this.signal });
    return h("div", { class: "field" }, h("label", { for: id }, label), input);
  }

  private facing(id: string, value: Facing, onChange: (f: Facing) => void): HTMLElement {
    const select = h(
      "select",
      { id },
      ...FACINGS.map(([f, label]) => h("option", { value: f, selected: f === value }, label)),
    );
    select.addEventListener("change", () => onChange(select.value as Facing), { signal: this.signal });
    return h("div", { class: "field" }, h("label", { for: id }, "Facing"), select);
  }

  private button(id: string, label: string, cmd: EditCommand): HTMLElement {
    const b = h("button", { id, type: "button" }, label);
    b.addEventListener("click", () => this.send(cmd), { signal: this.signal });
    return b;
  }

  private fields(scene: Scene, ref: ItemRef | null): HTMLElement[] {
    const moveTo = (r: ItemRef, x: number, y: number) =>
      this.send({ type: "moveTo", ref: r, x, y, free: true });
    if (ref === null)
      return [
        h(
          "p",
          { class: "muted" },
          "Select an item in the top view (click it, or Tab to it) to edit it here.",
        ),
      ];
    switch (ref.kind) {
      case "static": {
        const o = scene.staticObstacles[ref.index];
        if (!o) return [];
        const timed = h("input", { id: "prop-timed", type: "checkbox", checked: o.activeMs !== undefined });
        timed.addEventListener(
          "change",
          () =>
            this.send({ type: "setActive", index: ref.index, activeMs: timed.checked ? [0, 10_000] : null }),
          { signal: this.signal },
        );
        const window = o.activeMs;
        return [
          h("h3", {}, `Furniture ${o.name}`),
          this.text("prop-name", "Name", o.name, (name) => this.send({ type: "setName", ref, name })),
          this.num("prop-x", "x (tiles)", o.x, (x) => moveTo(ref, x, o.y)),
          this.num("prop-y", "y (tiles)", o.y, (y) => moveTo(ref, o.x, y)),
          this.num("prop-w", "Width (tiles)", o.w, (w) =>
            this.send({ type: "resizeTo", ref, w, h: o.h, free: true }),
          ),
          this.num("prop-h", "Depth (tiles)", o.h, (hh) =>
            this.send({ type: "resizeTo", ref, w: o.w, h: hh, free: true }),
          ),
          h(
            "div",
            { class: "field check" },
            timed,
            h("label", { for: "prop-timed" }, "Only there for a while (a person, a bag)"),
          ),
          ...(window
            ? [
                this.num(
                  "prop-from",
                  "There from (ms)",
                  window[0],
                  (from) => this.send({ type: "setActive", index: ref.index, activeMs: [from, window[1]] }),
                  100,
                ),
                this.num(
                  "prop-to",
                  "Gone at (ms)",
                  window[1],
                  (to) => this.send({ type: "setActive", index: ref.index, activeMs: [window[0], to] }),
                  100,
                ),
              ]
            : []),
          this.button("prop-remove", "Delete furniture", { type: "remove", ref }),
        ];
      }
      case "moving":
      case "waypoint": {
        const o = scene.movingObstacles[ref.index];
        if (!o) return [];
        const m: ItemRef = { kind: "moving", index: ref.index };
        const points = o.path.map((p, point) => {
          const wp: ItemRef = { kind: "waypoint", index: ref.index, point };
          return h(
            "li",
            { class: ref.kind === "waypoint" && ref.point === point ? "current" : undefined },
            this.num(`prop-wp${point}-x`, `Waypoint ${point + 1} x`, p.x, (x) => moveTo(wp, x, p.y)),
            this.num(`prop-wp${point}-y`, `y`, p.y, (y) => moveTo(wp, p.x, y)),
            o.path.length > 2
              ? this.button(`prop-wp${point}-remove`, "Remove", { type: "remove", ref: wp })
              : null,
          );
        });
        return [
          h("h3", {}, `Moving obstacle ${o.name}`),
          this.text("prop-name", "Name", o.name, (name) => this.send({ type: "setName", ref: m, name })),
          this.num("prop-w", "Width (tiles)", o.w, (w) =>
            this.send({ type: "resizeTo", ref: m, w, h: o.h, free: true }),
          ),
          this.num("prop-h", "Depth (tiles)", o.h, (hh) =>
            this.send({ type: "resizeTo", ref: m, w: o.w, h: hh, free: true }),
          ),
          this.num(
            "prop-speed",
            "Speed (tiles/s)",
            o.speed,
            (speed) => this.send({ type: "setSpeed", index: ref.index, speed }),
            0.1,
            0.1,
          ),
          h("ol", { class: "waypoints", "aria-label": "Waypoints, travelled back and forth" }, ...points),
          this.button("prop-add-waypoint", "Add waypoint", { type: "addWaypoint", index: ref.index }),
          this.button("prop-remove", "Delete moving obstacle", { type: "remove", ref: m }),
        ];
      }
      case "robot":
        return [
          h("h3", {}, "Robot's start"),
          this.num("prop-col", "Column", scene.robot.col, (c) => moveTo(ref, c, scene.robot.row), 1),
          this.num("prop-row", "Row", scene.robot.row, (r) => moveTo(ref, scene.robot.col, r), 1),
          this.facing("prop-facing", scene.robot.facing, (facing) =>
            this.send({ type: "setFacing", ref, facing }),
          ),
          h("p", { class: "muted" }, "The start sonar (sonar1) moves to the wall nearest the start tile."),
        ];
      case "end":
        return [
          h("h3", {}, "End-point"),
          this.num("prop-col", "Column", scene.end.col, (c) => moveTo(ref, c, scene.end.row), 1),
          this.num("prop-row", "Row", scene.end.row, (r) => moveTo(ref, scene.end.col, r), 1),
          h("p", { class: "muted" }, "The end-point sonar (sonar2) moves to the wall nearest the end tile."),
        ];
      case "sonar": {
        const so = scene.sonars.find((x) => x.name === ref.name);
        if (!so) return [];
        return [
          h("h3", {}, `${ref.name === "sonar1" ? "Start" : "End-point"} sonar (${ref.name})`),
          this.num("prop-x", "x (tiles)", so.x, (x) => moveTo(ref, x, so.y), 0.5),
          this.num("prop-y", "y (tiles)", so.y, (y) => moveTo(ref, so.x, y), 0.5),
          this.facing("prop-facing", so.facing, (facing) => this.send({ type: "setFacing", ref, facing })),
        ];
      }
    }
  }
}

import { parseScene, type Scene } from "../../../../shared/scene.js";
import type { ApiClient, ApiResult } from "../../ApiClient.js";
import { h, say } from "../../dom.js";
import { RoomView } from "../../room/RoomView.js";
import { EditorProps } from "./EditorProps.js";
import {
  edit,
  openEditor,
  problemItem,
  redo,
  undo,
  type EditCommand,
  type EditorState,
} from "./roomEditorModel.js";
import { TopView } from "./TopView.js";

export interface RoomEditorOptions {
  scene: Scene;
  /** the saved room this edits (Save over writes it); null for a new room or a copy of a built-in one */
  savedAs: string | null;
  /** the robot "Use for robot" switches */
  robot: () => string;
  unauthorized: (result: ApiResult<unknown>) => boolean;
  closed: () => void;
}

/**
 * The room editor: the top view (TopView) beside the live 3D preview (RoomView, the dashboard's own room
 * component), the selected item's fields (EditorProps), undo/redo, and save / save as new / use for the
 * robot. Every edit goes through the pure model (roomEditorModel.ts), which also says, in the server's
 * words, what would stop a save.
 */
export class RoomEditor {
  readonly element: HTMLElement;
  private readonly abort = new AbortController();
  private state: EditorState;
  private savedAs: string | null;
  /** the scene as last saved, to know what is unsaved */
  private saved: string | null;
  private readonly top: TopView;
  private readonly props: EditorProps;
  private readonly previewArea = h("div", {
    id: "editor-preview",
    class: "editor-preview",
    tabindex: 0,
    role: "region",
    "aria-label": "3D preview of the room: drag to turn, scroll to zoom",
  });
  private readonly preview = new RoomView(this.previewArea);
  private readonly previewBox: HTMLElement;
  private previewFrame = 0;
  private closeArmed = false;
  private readonly ui: {
    name: HTMLInputElement;
    cols: HTMLInputElement;
    rows: HTMLInputElement;
    undo: HTMLButtonElement;
    redo: HTMLButtonElement;
    problem: HTMLElement;
    save: HTMLButtonElement;
    saveNew: HTMLButtonElement;
    use: HTMLButtonElement;
    message: HTMLElement;
  };

  constructor(
    private readonly api: ApiClient,
    private readonly options: RoomEditorOptions,
  ) {
    const { signal } = this.abort;
    this.state = openEditor(options.scene);
    this.savedAs = options.savedAs;
    this.saved = options.savedAs ? JSON.stringify(options.scene) : null;
    this.top = new TopView((cmd) => this.send(cmd), signal);
    this.props = new EditorProps((cmd) => this.send(cmd), signal);
    const button = (id: string, label: string, run: () => void, cls = "") => {
      const b = h("button", { id, type: "button", class: cls || undefined }, label);
      b.addEventListener("click", run, { signal });
      return b;
    };
    const numberField = (id: string, label: string, value: number) =>
      h("input", { id, type: "number", min: 2, max: 60, step: 1, value, "aria-label": label });
    this.ui = {
      name: h("input", {
        id: "editor-name",
        value: options.scene.name,
        autocapitalize: "none",
        spellcheck: "false",
      }),
      cols: numberField("editor-cols", "Columns", options.scene.room.cols),
      rows: numberField("editor-rows", "Rows", options.scene.room.rows),
      undo: button("editor-undo", "Undo", () => this.undo()),
      redo: button("editor-redo", "Redo", () => this.redo()),
      problem: h("p", { id: "editor-problem", role: "status", "aria-live": "polite" }),
      save: button("editor-save", "Save", () => void this.save(false), "primary"),
      saveNew: button("editor-save-new", "Save as new room", () => void this.save(true)),
      use: button("editor-use", "Use for robot", () => void this.use()),
      message: h("p", { id: "editor-message", role: "alert", hidden: true }),
    };
    const ui = this.ui;
    ui.name.addEventListener("change", () => this.send({ type: "renameRoom", name: ui.name.value.trim() }), {
      signal,
    });
    const resize = () =>
      this.send({ type: "resizeRoom", cols: ui.cols.valueAsNumber, rows: ui.rows.valueAsNumber });
    ui.cols.addEventListener("change", resize, { signal });
    ui.rows.addEventListener("change", resize, { signal });
    this.previewBox = h(
      "div",
      { class: "editor-preview-box" },
      h("h3", {}, "3D preview"),
      this.previewArea,
      h("p", { id: "editor-preview-fallback", class: "error", hidden: true }),
    );
    this.element = h(
      "section",
      { id: "room-editor", class: "card room-editor", "aria-labelledby": "room-editor-title" },
      h(
        "div",
        { class: "page-head" },
        h("h2", { id: "room-editor-title", tabindex: -1 }, "Room editor"),
        button("editor-close", "Close", () => this.tryClose()),
      ),
      h(
        "div",
        { class: "editor-fields" },
        h("div", { class: "field" }, h("label", { for: "editor-name" }, "Room name"), ui.name),
        h(
          "div",
          { class: "field" },
          h("span", { id: "editor-size-label" }, "Size (columns × rows)"),
          h(
            "span",
            { class: "size-inputs", role: "group", "aria-labelledby": "editor-size-label" },
            ui.cols,
            " × ",
            ui.rows,
          ),
        ),
      ),
      h(
        "div",
        { class: "editor-tools", role: "toolbar", "aria-label": "Edit" },
        ui.undo,
        ui.redo,
        button("editor-add-furniture", "Add furniture", () => this.send({ type: "addFurniture" })),
        button("editor-add-moving", "Add moving obstacle", () => this.send({ type: "addMoving" })),
      ),
      ui.problem,
      h(
        "div",
        { class: "editor-views" },
        h("div", { class: "editor-top" }, this.top.element),
        this.previewBox,
      ),
      this.props.element,
      h(
        "p",
        { class: "muted keys" },
        "Drag to move (snaps to tiles; hold Alt to place freely). Tab selects, arrows move, Shift+arrows resize, Delete removes, Ctrl+Z undoes, Ctrl+Shift+Z redoes.",
      ),
      h("div", { class: "editor-save" }, ui.save, ui.saveNew, ui.use),
      ui.message,
    );
    this.element.addEventListener("keydown", (e) => this.shortcut(e), { signal });
  }

  start(): void {
    const ok = this.preview.start();
    say(
      this.previewBox.querySelector("#editor-preview-fallback") as HTMLElement,
      ok ? null : "The 3D preview needs WebGL, which is off.",
    );
    this.render();
    (this.element.querySelector("#room-editor-title") as HTMLElement).focus();
  }

  close(): void {
    this.abort.abort();
    cancelAnimationFrame(this.previewFrame);
    this.preview.stop();
    this.element.remove();
  }

  private tryClose(): void {
    if (this.dirty() && !this.closeArmed) {
      this.closeArmed = true;
      this.tell("This room has unsaved changes: press Close again to leave them.", true);
      return;
    }
    this.close();
    this.options.closed();
  }

  private dirty(): boolean {
    return this.saved !== JSON.stringify(this.state.scene);
  }

  private send(cmd: EditCommand): void {
    const next = edit(this.state, cmd);
    if (next === this.state) return;
    this.state = next;
    this.render();
  }

  private undo(): void {
    this.state = undo(this.state);
    this.render();
  }

  private redo(): void {
    this.state = redo(this.state);
    this.render();
  }

  private shortcut(e: KeyboardEvent): void {
    if (!(e.ctrlKey || e.metaKey) || (e.key.toLowerCase() !== "z" && e.key.toLowerCase() !== "y")) return;
    // text fields keep their own undo
    if (e.target instanceof HTMLInputElement && e.target.type === "text") return;
    e.preventDefault();
    if (e.key.toLowerCase() === "y" || e.shiftKey) this.redo();
    else this.undo();
  }

  private render(): void {
    const { scene, selected, problem } = this.state;
    const ui = this.ui;
    this.closeArmed = false;
    this.top.show(scene, selected, problemItem(problem));
    this.props.show(scene, selected);
    if (document.activeElement !== ui.name) ui.name.value = scene.name;
    ui.cols.value = String(scene.room.cols);
    ui.rows.value = String(scene.room.rows);
    ui.undo.disabled = this.state.past.length === 0;
    ui.redo.disabled = this.state.future.length === 0;
    ui.problem.textContent = problem === null ? "This room can be saved." : `Cannot be saved: ${problem}`;
    ui.problem.className = problem === null ? "ok" : "error";
    const dirty = this.dirty();
    ui.save.disabled = problem !== null || this.savedAs === null || !dirty;
    // a new room (or a copy of a built-in one) has nothing to save over
    ui.save.hidden = this.savedAs === null;
    ui.save.textContent = `Save over ${this.savedAs ?? ""}`;
    ui.saveNew.disabled = problem !== null;
    ui.use.disabled = this.savedAs === null || dirty;
    ui.use.textContent = `Use for ${this.options.robot()}`;
    ui.use.title = ui.use.disabled ? "save the room first" : "";
    this.schedulePreview();
  }

  /** the 3D preview follows the draft, once a frame at most (a drag sends many edits a frame) */
  private schedulePreview(): void {
    cancelAnimationFrame(this.previewFrame);
    this.previewFrame = requestAnimationFrame(() => {
      let scene: Scene;
      try {
        scene = parseScene(this.state.scene);
      } catch {
        return; // not a scene yet (the preview keeps the last one that was)
      }
      this.preview.setScene(scene);
      this.preview.pushSnapshot({
        t: 0,
        robot: {
          x: scene.robot.col + 0.5,
          y: scene.robot.row + 0.5,
          heading: { n: 0, e: 90, s: 180, w: 270 }[scene.robot.facing],
          moving: false,
        },
        moving: scene.movingObstacles.map((o) => ({
          name: o.name,
          w: o.w,
          h: o.h,
          ...(o.path[0] ?? { x: 0, y: 0 }),
        })),
        activeStatics: scene.staticObstacles.map((o) => o.name),
        sonars: [],
        visited: [],
      });
    });
  }

  private tell(text: string | null, bad: boolean): void {
    this.ui.message.className = bad ? "error" : "ok";
    say(this.ui.message, text);
  }

  private async save(asNew: boolean): Promise<void> {
    const scene = this.state.scene;
    const result =
      asNew || this.savedAs === null
        ? await this.api.createRoom(scene)
        : await this.api.saveRoom(this.savedAs, scene);
    if (this.options.unauthorized(result)) return;
    if (!result.ok) return this.tell(result.error, true);
    this.savedAs = result.value.id;
    this.saved = JSON.stringify(scene);
    this.tell(`Saved as ${result.value.id}.`, false);
    this.render();
  }

  private async use(): Promise<void> {
    if (this.savedAs === null) return;
    const robot = this.options.robot();
    const result = await this.api.useRoom(robot, this.savedAs);
    if (this.options.unauthorized(result)) return;
    if (!result.ok) return this.tell(result.error, true);
    this.tell(`${robot} now runs ${this.savedAs}.`, false);
  }
}

import type { Scene } from "../../../../shared/scene.js";
import type { ApiClient, ApiResult, RoomListEntry } from "../../ApiClient.js";
import { byId, h, say } from "../../dom.js";
import { blankRoom } from "./roomEditorModel.js";
import { RoomEditor } from "./RoomEditor.js";
import { sessionLost } from "../../sessionLost.js";

/** A free room id for a copy or a new room: `base`, `base-2`, `base-3`, … (within the 40 characters). */
function freeId(base: string, taken: ReadonlySet<string>): string {
  const stem = base.slice(0, 36);
  if (!taken.has(stem)) return stem;
  for (let i = 2; ; i++) if (!taken.has(`${stem}-${i}`)) return `${stem}-${i}`;
}

/**
 * The admins' Rooms page: the library (built-in and saved rooms) with what each robot runs, and the actions
 * on a room (edit, duplicate, rename, delete, export, use for a robot, forget its map), the import of a
 * scene JSON or a 2018 sceneConfig.js, and the room editor. What the server refuses is shown in its words
 * beside the action. Built when the page opens, removed when it closes.
 */
export class RoomsPage {
  private readonly root = byId("rooms-content", HTMLElement);
  private abort = new AbortController();
  private editor: RoomEditor | null = null;
  private rooms: RoomListEntry[] = [];
  /** which room each robot runs, from GET /api/robots */
  private robotRooms = new Map<string, string>();
  private robot: string;
  private listMessage: HTMLElement | null = null;
  private list: HTMLElement | null = null;
  private robotSelect: HTMLSelectElement | null = null;

  constructor(
    private readonly api: ApiClient,
    private readonly onUnauthorized: () => void,
  ) {
    this.robot = api.robot;
  }

  async open(): Promise<void> {
    this.close();
    this.abort = new AbortController();
    this.robot = this.api.robot;
    this.root.replaceChildren(this.libraryCard(), this.importCard());
    await this.refresh();
  }

  close(): void {
    this.abort.abort();
    this.editor?.close();
    this.editor = null;
    this.root.replaceChildren();
    this.list = this.listMessage = this.robotSelect = null;
  }

  /** Handles a 401 (the session is gone); true when it did. */
  private unauthorized(result: ApiResult<unknown>): boolean {
    return sessionLost(result, this.onUnauthorized);
  }

  private async refresh(): Promise<void> {
    const [rooms, robots] = await Promise.all([this.api.rooms(), this.api.robots()]);
    if (this.unauthorized(rooms) || this.unauthorized(robots)) return;
    if (!this.list) return; // closed meanwhile
    if (robots.ok) {
      this.robotRooms = new Map(robots.value.map((r) => [r.robot, r.room]));
      this.renderRobots();
    }
    if (!rooms.ok) {
      say(this.listMessage as HTMLElement, `The rooms cannot be read: ${rooms.error}`);
      return;
    }
    this.rooms = rooms.value;
    this.renderList();
  }

  private libraryCard(): HTMLElement {
    this.listMessage = h("p", { id: "rooms-message", class: "error", role: "alert", hidden: true });
    this.list = h("ul", { id: "rooms-list", class: "rooms-list", "aria-label": "Rooms" });
    this.robotSelect = h("select", { id: "rooms-robot" });
    this.robotSelect.addEventListener(
      "change",
      () => {
        this.robot = (this.robotSelect as HTMLSelectElement).value;
        this.renderList();
      },
      { signal: this.abort.signal },
    );
    const newRoom = h("button", { id: "room-new", type: "button" }, "New room");
    newRoom.addEventListener("click", () => this.edit(null, blankRoom(this.freeId("my-room"))), {
      signal: this.abort.signal,
    });
    return h(
      "section",
      { class: "card", "aria-labelledby": "rooms-title" },
      h("div", { class: "page-head" }, h("h2", { id: "rooms-title", tabindex: -1 }, "Rooms"), newRoom),
      h(
        "p",
        { class: "muted" },
        "Each robot runs one room. Switch a robot to another room while it is not cleaning; each room keeps its own saved map.",
      ),
      h("div", { class: "robot-pick" }, h("label", { for: "rooms-robot" }, "Robot"), this.robotSelect),
      this.listMessage,
      this.list,
    );
  }

  private renderRobots(): void {
    const select = this.robotSelect;
    if (!select) return;
    const ids = [...new Set([this.robot, ...this.robotRooms.keys()])].sort();
    select.replaceChildren(
      ...ids.map((id) =>
        h(
          "option",
          { value: id, selected: id === this.robot },
          `${id} (runs ${this.robotRooms.get(id) ?? "?"})`,
        ),
      ),
    );
  }

  private freeId(base: string): string {
    return freeId(base, new Set(this.rooms.map((r) => r.id)));
  }

  private renderList(): void {
    const list = this.list;
    if (!list) return;
    say(this.listMessage as HTMLElement, null);
    list.replaceChildren(...this.rooms.map((room) => this.roomItem(room)));
  }

  private roomItem(room: RoomListEntry): HTMLElement {
    const { signal } = this.abort;
    const current = this.robotRooms.get(this.robot) === room.id;
    const users = [...this.robotRooms].filter(([, r]) => r === room.id).map(([robot]) => robot);
    const message = h("p", { class: "room-message", role: "alert", hidden: true });
    const button = (label: string, action: string, run: () => Promise<void> | void, disabled = false) => {
      const b = h("button", { type: "button", "data-action": action, disabled }, label);
      b.addEventListener(
        "click",
        () => {
          say(message, null);
          void run();
        },
        { signal },
      );
      return b;
    };
    const answer = async (work: Promise<ApiResult<unknown>>, done: string | null) => {
      const result = await work;
      if (this.unauthorized(result)) return false;
      if (!result.ok) {
        message.classList.add("error");
        say(message, result.error);
        return false;
      }
      if (done) {
        message.classList.remove("error");
        say(message, done);
      }
      return true;
    };
    const renameForm = this.renameForm(room, message, answer);
    const inUse = users.length > 0;
    const actions = h(
      "div",
      { class: "room-actions" },
      button(room.builtIn ? "Edit a copy" : "Edit", "edit", async () => {
        const scene = await this.api.room(room.id);
        if (!(await answer(Promise.resolve(scene), null)) || !scene.ok) return;
        if (room.builtIn) this.edit(null, { ...scene.value, name: this.freeId(`${room.id}-copy`) });
        else this.edit(room.id, scene.value);
      }),
      button("Duplicate", "duplicate", async () => {
        const scene = await this.api.room(room.id);
        if (!(await answer(Promise.resolve(scene), null)) || !scene.ok) return;
        const copy = { ...scene.value, name: this.freeId(`${room.id}-copy`) };
        if (await answer(this.api.createRoom(copy), null)) await this.refresh();
      }),
      room.builtIn
        ? null
        : button("Rename", "rename", () => {
            renameForm.hidden = !renameForm.hidden;
            if (!renameForm.hidden) renameForm.querySelector("input")?.focus();
          }),
      room.builtIn
        ? null
        : button("Delete", "delete", async () => {
            if (await answer(this.api.deleteRoom(room.id), null)) await this.refresh();
          }),
      h(
        "a",
        {
          class: "button-link",
          href: `/api/rooms/${room.id}`,
          download: `${room.id}.json`,
          "data-action": "export",
        },
        "Export",
      ),
      button(
        current ? `${this.robot} runs it` : `Use for ${this.robot}`,
        "use",
        async () => {
          if (await answer(this.api.useRoom(this.robot, room.id), null)) await this.refresh();
        },
        current,
      ),
      button("Forget its map", "forget-map", () =>
        answer(
          this.api.forgetMap(room.id),
          "Its saved map is forgotten: the next run starts from an empty map.",
        ).then(() => undefined),
      ),
    );
    return h(
      "li",
      { class: "room-item", "data-room": room.id },
      h(
        "div",
        { class: "room-line" },
        h("strong", {}, room.name),
        h("span", { class: "muted" }, `${room.cols}×${room.rows}`),
        room.builtIn ? h("span", { class: "tag" }, "built-in") : h("span", { class: "tag saved" }, "saved"),
        inUse ? h("span", { class: "tag in-use" }, `runs on ${users.join(", ")}`) : null,
      ),
      actions,
      renameForm,
      message,
    );
  }

  private renameForm(
    room: RoomListEntry,
    message: HTMLElement,
    answer: (work: Promise<ApiResult<unknown>>, done: string | null) => Promise<boolean>,
  ): HTMLFormElement {
    const inputId = `rename-${room.id}`;
    const input = h("input", {
      id: inputId,
      value: room.id,
      required: true,
      autocapitalize: "none",
      spellcheck: "false",
    });
    const form = h(
      "form",
      { class: "rename-form", hidden: true, novalidate: true },
      h("label", { for: inputId }, "New name"),
      input,
      h("button", { type: "submit" }, "Rename"),
    );
    form.addEventListener(
      "submit",
      (e) => {
        e.preventDefault();
        void (async () => {
          say(message, null);
          const scene = await this.api.room(room.id);
          if (!(await answer(Promise.resolve(scene), null)) || !scene.ok) return;
          if (await answer(this.api.saveRoom(room.id, { ...scene.value, name: input.value.trim() }), null))
            await this.refresh();
        })();
      },
      { signal: this.abort.signal },
    );
    return form;
  }

  private importCard(): HTMLElement {
    const { signal } = this.abort;
    const file = h("input", {
      id: "room-import-file",
      type: "file",
      accept: ".json,.js,application/json,text/javascript",
    });
    const name = h("input", {
      id: "room-import-name",
      autocapitalize: "none",
      spellcheck: "false",
      "aria-describedby": "room-import-name-hint",
    });
    const distance = h("input", {
      id: "room-import-distance",
      type: "number",
      min: 0.1,
      max: 10,
      step: 0.1,
      value: 5,
    });
    const message = h("p", { id: "room-import-message", role: "alert", hidden: true });
    const form = h(
      "form",
      { id: "room-import", class: "room-import", novalidate: true },
      h(
        "div",
        { class: "field" },
        h("label", { for: "room-import-file" }, "Scene file (.json, or a 2018 sceneConfig.js)"),
        file,
      ),
      h(
        "div",
        { class: "field" },
        h("label", { for: "room-import-name" }, "Name"),
        name,
        h("small", { id: "room-import-name-hint" }, "a 2018 file has none: lowercase letters, digits, '-'"),
      ),
      h(
        "div",
        { class: "field" },
        h("label", { for: "room-import-distance" }, "Start distance (tiles, 2018 files)"),
        distance,
      ),
      h("button", { type: "submit" }, "Import"),
      message,
    );
    file.addEventListener(
      "change",
      () => {
        const picked = file.files?.[0];
        if (picked && name.value === "")
          name.value = picked.name
            .replace(/\.(json|js)$/i, "")
            .toLowerCase()
            .replace(/[^a-z0-9-]+/g, "-")
            .slice(0, 40);
      },
      { signal },
    );
    form.addEventListener(
      "submit",
      (e) => {
        e.preventDefault();
        void this.importFile(file.files?.[0] ?? null, name.value.trim(), distance.valueAsNumber, message);
      },
      { signal },
    );
    return h(
      "section",
      { class: "card", "aria-labelledby": "room-import-title" },
      h("h2", { id: "room-import-title" }, "Import a room"),
      form,
    );
  }

  private async importFile(
    file: File | null,
    name: string,
    startDistance: number,
    message: HTMLElement,
  ): Promise<void> {
    const fail = (text: string) => {
      message.className = "error";
      say(message, text);
    };
    if (!file) return fail("Choose a file first.");
    const text = await file.text();
    let body: unknown;
    if (/\.js$/i.test(file.name)) body = { legacy: text, name, startDistance };
    else {
      try {
        body = JSON.parse(text) as unknown;
      } catch (err) {
        return fail(`${file.name} is not JSON: ${(err as Error).message}`);
      }
      // a name typed here wins over the file's own
      if (name !== "" && typeof body === "object" && body !== null) body = { ...body, name };
    }
    const result = await this.api.createRoom(body);
    if (this.unauthorized(result)) return;
    if (!result.ok) return fail(result.error);
    message.className = "ok";
    say(message, `Imported as ${result.value.id}.`);
    await this.refresh();
  }

  /** Open the editor over `scene`; `savedAs` is the saved room it edits (null: a new room). */
  private edit(savedAs: string | null, scene: Scene): void {
    this.editor?.close();
    const editor = new RoomEditor(this.api, {
      scene,
      savedAs,
      robot: () => this.robot,
      unauthorized: (r) => this.unauthorized(r),
      closed: () => {
        this.editor = null;
        for (const el of this.root.children) (el as HTMLElement).hidden = false;
        editorHost.remove();
        void this.refresh();
        byId("rooms-title", HTMLElement).focus();
      },
    });
    for (const el of this.root.children) (el as HTMLElement).hidden = true;
    const editorHost = editor.element;
    this.root.append(editorHost);
    this.editor = editor;
    editor.start();
  }
}

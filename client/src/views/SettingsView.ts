import { NewUserBodySchema, ROLE_NAMES, type UserRecord } from "../../../shared/api.js";
import { RuntimeSettingsSchema, type RuntimeSettings } from "../../../shared/settings.js";
import { parseWith } from "../../../shared/validation.js";
import type { ApiClient, ApiResult } from "../ApiClient.js";
import { byId, h, say, TIME_OF_DAY_INPUT } from "../dom.js";
import { formatDateTime } from "../format.js";
import { sessionLost } from "../sessionLost.js";

/**
 * The admin page: the runtime settings (thresholds, window, strategy, …; the cleaner applies them from its
 * next START) and the users. Its form is built when the page opens and removed when it closes, so its fields
 * exist only while an admin looks at them.
 */
export class SettingsView {
  private readonly root = byId("settings-content", HTMLElement);
  private abort = new AbortController();
  private settingsMessage: HTMLElement | null = null;
  private usersMessage: HTMLElement | null = null;
  private usersBody: HTMLTableSectionElement | null = null;

  constructor(
    private readonly api: ApiClient,
    private readonly me: string,
    private readonly onUnauthorized: () => void,
  ) {}

  async open(): Promise<void> {
    this.close();
    this.abort = new AbortController();
    const [settings, users] = await Promise.all([this.api.settings(), this.api.users()]);
    if (this.unauthorized(settings) || this.unauthorized(users)) return;
    this.root.replaceChildren(
      this.settingsForm(settings.ok ? settings.value : null, settings.ok ? null : settings.error),
      this.usersSection(),
    );
    if (users.ok) this.renderUsers(users.value);
    else say(this.usersMessage as HTMLElement, `The users cannot be read: ${users.error}`);
  }

  close(): void {
    this.abort.abort();
    this.root.replaceChildren();
    this.settingsMessage = this.usersMessage = this.usersBody = null;
  }

  private unauthorized(result: ApiResult<unknown>): boolean {
    return sessionLost(result, this.onUnauthorized);
  }

  private settingsForm(s: RuntimeSettings | null, error: string | null): HTMLElement {
    const field = (id: string, label: string, input: HTMLElement, hint?: string) =>
      h(
        "div",
        { class: "field" },
        h("label", { for: id }, label),
        input,
        hint ? h("small", { id: `${id}-hint` }, hint) : null,
      );
    const num = (id: string, value: number | undefined, step: string, min: number, max: number) =>
      h("input", {
        id,
        type: "number",
        step,
        min,
        max,
        value,
        required: true,
        "aria-describedby": `${id}-hint`,
      });
    const strategy = h(
      "select",
      { id: "set-strategy" },
      h("option", { value: "default", selected: s?.strategy === "default" }, "default (ours)"),
      h("option", { value: "seed", selected: s?.strategy === "seed" }, "seed (the 2018 rule)"),
    );
    const message = h("p", { id: "settings-message", role: "status", hidden: true });
    this.settingsMessage = message;
    const form = h(
      "form",
      { id: "settings-form", class: "settings-form", novalidate: true },
      field(
        "set-max-temperature",
        "Highest temperature (°C)",
        num("set-max-temperature", s?.maxTemperature, "0.1", -20, 60),
        "START is refused and a run stops above this",
      ),
      field(
        "set-window-from",
        "Working window from",
        h("input", { id: "set-window-from", ...TIME_OF_DAY_INPUT, value: s?.window.from, required: true }),
      ),
      field(
        "set-window-to",
        "Working window to",
        h("input", { id: "set-window-to", ...TIME_OF_DAY_INPUT, value: s?.window.to, required: true }),
        "it may wrap midnight",
      ),
      field(
        "set-start-distance",
        "Start distance (tiles)",
        num("set-start-distance", s?.startDistance, "0.1", 0.1, 10),
        "sonar1 must see the robot this close for START",
      ),
      field(
        "set-sensor-timeout",
        "Sensor timeout (ms)",
        num("set-sensor-timeout", s?.sensorTimeoutMs, "100", 500, 600000),
        "a silent thermometer or clock this long stops the run",
      ),
      field(
        "set-blink",
        "Lamp blink half-period (ms)",
        num("set-blink", s?.blinkMs, "50", 100, 10000),
        "on this long, then off this long, while cleaning",
      ),
      field("set-strategy", "Cleaning strategy", strategy),
      h(
        "div",
        { class: "field check" },
        h("input", { id: "set-use-map", type: "checkbox", checked: s?.useMap ?? true }),
        h("label", { for: "set-use-map" }, "Use the saved map of the room at START"),
      ),
      h("button", { type: "submit", id: "settings-save" }, "Save settings"),
      message,
    );
    form.addEventListener("submit", (e) => void this.save(e, form), { signal: this.abort.signal });
    if (error) say(message, `The settings cannot be read: ${error}`);
    return h(
      "section",
      { class: "card", "aria-labelledby": "settings-title" },
      h("h2", { id: "settings-title" }, "Runtime settings"),
      h("p", { class: "muted" }, "The cleaner applies changed settings from its next START."),
      form,
    );
  }

  private async save(event: SubmitEvent, form: HTMLFormElement): Promise<void> {
    event.preventDefault();
    const value = (id: string) => (form.querySelector(`#${id}`) as HTMLInputElement).value;
    const number = (id: string) => (form.querySelector(`#${id}`) as HTMLInputElement).valueAsNumber;
    const body = parseWith(RuntimeSettingsSchema, {
      maxTemperature: number("set-max-temperature"),
      window: { from: value("set-window-from"), to: value("set-window-to") },
      startDistance: number("set-start-distance"),
      sensorTimeoutMs: number("set-sensor-timeout"),
      blinkMs: number("set-blink"),
      strategy: (form.querySelector("#set-strategy") as HTMLSelectElement).value,
      useMap: (form.querySelector("#set-use-map") as HTMLInputElement).checked,
    });
    const message = this.settingsMessage as HTMLElement;
    if (!body.ok) return this.tell(message, `Not saved: ${body.error}`, "error");
    const result = await this.api.saveSettings(body.value);
    if (this.unauthorized(result)) return;
    if (result.ok) this.tell(message, "Saved. The cleaner uses them from its next START.", "info");
    else this.tell(message, `Not saved: ${result.error}`, "error");
  }

  private usersSection(): HTMLElement {
    const body = h("tbody", { id: "users-rows" });
    this.usersBody = body;
    const message = h("p", { id: "users-message", role: "status", hidden: true });
    this.usersMessage = message;
    const form = h(
      "form",
      { id: "add-user-form", class: "add-user", novalidate: true },
      h("label", { for: "new-user-name" }, "New user's name"),
      h("input", { id: "new-user-name", autocomplete: "off", autocapitalize: "none", required: true }),
      h("label", { for: "new-user-secret" }, "Their password (8+ characters)"),
      h("input", { id: "new-user-secret", type: "password", autocomplete: "new-password", required: true }),
      h("label", { for: "new-user-role" }, "Role"),
      h(
        "select",
        { id: "new-user-role" },
        ...ROLE_NAMES.map((r) => h("option", { value: r, selected: r === "operator" }, r)),
      ),
      h("button", { type: "submit" }, "Add user"),
    );
    form.addEventListener("submit", (e) => void this.addUser(e, form), { signal: this.abort.signal });
    return h(
      "section",
      { class: "card", "aria-labelledby": "users-title" },
      h("h2", { id: "users-title" }, "Users"),
      h(
        "p",
        { class: "muted" },
        "Admins change settings and users and set the simulated devices; operators START, STOP and watch.",
      ),
      h(
        "div",
        { class: "table-wrap" },
        h(
          "table",
          { id: "users-table" },
          h(
            "thead",
            {},
            h(
              "tr",
              {},
              h("th", { scope: "col" }, "Name"),
              h("th", { scope: "col" }, "Role"),
              h("th", { scope: "col" }, "Since"),
              h("th", { scope: "col" }, "Actions"),
            ),
          ),
          body,
        ),
      ),
      form,
      message,
    );
  }

  private renderUsers(users: readonly UserRecord[]): void {
    const body = this.usersBody;
    if (!body) return;
    body.replaceChildren(
      ...users.map((u) => {
        const role = h(
          "select",
          { "aria-label": `Role of ${u.name}` },
          ...ROLE_NAMES.map((r) => h("option", { value: r, selected: r === u.role }, r)),
        );
        role.addEventListener(
          "change",
          () =>
            void this.change(
              u.name,
              { role: role.value as UserRecord["role"] },
              `${u.name} is now ${role.value}.`,
            ),
          { signal: this.abort.signal },
        );
        const passwd = h("button", { type: "button" }, "New password");
        passwd.addEventListener("click", () => this.askPassword(u.name, passwd), {
          signal: this.abort.signal,
        });
        const remove = h(
          "button",
          { type: "button", class: "danger", disabled: u.name === this.me },
          "Remove",
        );
        remove.addEventListener("click", () => void this.remove(u.name), { signal: this.abort.signal });
        return h(
          "tr",
          { "data-user": u.name },
          h("th", { scope: "row" }, u.name),
          h("td", {}, role),
          h("td", {}, formatDateTime(u.createdAt)),
          h("td", { class: "actions" }, passwd, remove),
        );
      }),
    );
  }

  private askPassword(name: string, after: HTMLElement): void {
    const id = `passwd-${name.replace(/[^A-Za-z0-9_-]/g, "_")}`;
    if (document.getElementById(id)) return;
    const input = h("input", {
      id,
      type: "password",
      autocomplete: "new-password",
      "aria-label": `New password for ${name}`,
    });
    const ok = h("button", { type: "submit" }, "Set");
    const form = h("form", { class: "inline" }, input, ok);
    form.addEventListener(
      "submit",
      (e) => {
        e.preventDefault();
        if (input.value.length < 8)
          return this.tell(
            this.usersMessage as HTMLElement,
            "A password needs at least 8 characters.",
            "error",
          );
        void this.change(
          name,
          { password: input.value },
          `New password set for ${name}; their other sessions ended.`,
        );
      },
      { signal: this.abort.signal },
    );
    after.after(form);
    input.focus();
  }

  private async addUser(event: SubmitEvent, form: HTMLFormElement): Promise<void> {
    event.preventDefault();
    const get = (id: string) => (form.querySelector(`#${id}`) as HTMLInputElement | HTMLSelectElement).value;
    const body = parseWith(NewUserBodySchema, {
      name: get("new-user-name").trim(),
      password: get("new-user-secret"),
      role: get("new-user-role"),
    });
    const message = this.usersMessage as HTMLElement;
    if (!body.ok) return this.tell(message, `Not added: ${body.error}`, "error");
    const result = await this.api.addUser(body.value);
    if (this.unauthorized(result)) return;
    if (!result.ok) return this.tell(message, `Not added: ${result.error}`, "error");
    form.reset();
    this.tell(message, `Added ${result.value.name} (${result.value.role}).`, "info");
    await this.reloadUsers();
  }

  private async change(name: string, body: { role?: UserRecord["role"]; password?: string }, done: string) {
    const result = await this.api.updateUser(name, body);
    if (this.unauthorized(result)) return;
    const message = this.usersMessage as HTMLElement;
    if (result.ok) this.tell(message, done, "info");
    else this.tell(message, `Not changed: ${result.error}`, "error");
    await this.reloadUsers();
  }

  private async remove(name: string): Promise<void> {
    if (!window.confirm(`Remove ${name}? Their sessions end at once.`)) return;
    const result = await this.api.removeUser(name);
    if (this.unauthorized(result)) return;
    const message = this.usersMessage as HTMLElement;
    if (result.ok) this.tell(message, `Removed ${name}.`, "info");
    else this.tell(message, `Not removed: ${result.error}`, "error");
    await this.reloadUsers();
  }

  private async reloadUsers(): Promise<void> {
    const users = await this.api.users();
    if (users.ok) this.renderUsers(users.value);
  }

  private tell(el: HTMLElement, text: string, kind: "info" | "error"): void {
    say(el, text);
    el.dataset.kind = kind;
  }
}

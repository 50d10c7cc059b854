/**
 * Typed access to the elements of index.html. A missing or wrongly typed element is a build mistake, so it
 * throws at start-up instead of failing later on a null.
 */
export function byId<T extends HTMLElement>(id: string, type: new () => T, root: Document = document): T {
  const el = root.getElementById(id);
  if (!(el instanceof type)) throw new Error(`#${id} is missing or is not a ${type.name}`);
  return el;
}

/** Show or hide an element. */
export function show(el: HTMLElement, visible: boolean): void {
  el.hidden = !visible;
}

/** Replace an element's text and keep it hidden while there is nothing to say. */
export function say(el: HTMLElement, text: string | null): void {
  el.textContent = text ?? "";
  el.hidden = text === null || text === "";
}

/**
 * The attributes of a time-of-day field, typed as 24 h "HH:MM": a type=time field shows AM/PM in some
 * browser locales, and the console speaks 24 h everywhere.
 */
export const TIME_OF_DAY_INPUT = {
  type: "text",
  inputmode: "numeric",
  pattern: "([01][0-9]|2[0-3]):[0-5][0-9]",
  placeholder: "HH:MM",
  maxlength: 5,
  autocomplete: "off",
} as const;

type Child = Node | string | null | undefined | false;

/** Build an element: `h("button", { type: "button", class: "x" }, "Save")`. Attributes are set as attributes. */
export function h<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  attrs: Record<string, string | number | boolean | undefined> = {},
  ...children: Child[]
): HTMLElementTagNameMap[K] {
  const el = document.createElement(tag);
  for (const [name, value] of Object.entries(attrs)) {
    if (value === undefined || value === false) continue;
    el.setAttribute(name, value === true ? "" : String(value));
  }
  for (const child of children)
    if (child !== null && child !== undefined && child !== false) el.append(child);
  return el;
}

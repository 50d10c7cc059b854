import type { ApiResult } from "../ApiClient.js";
import { say } from "../dom.js";
import { sessionLost } from "../sessionLost.js";

export type NoticeKind = "info" | "error";

/**
 * One message line of a panel (a command's answer, a device set): shown with its kind (the CSS colours it),
 * hidden when there is nothing to say. `report` turns an API answer into it; a lost session goes to
 * `onUnauthorized` instead.
 */
export class Notice {
  constructor(
    private readonly el: HTMLElement,
    private readonly onUnauthorized: () => void,
  ) {}

  show(text: string, kind: NoticeKind): void {
    say(this.el, text);
    this.el.dataset.kind = kind;
  }

  clear(): void {
    say(this.el, null);
    delete this.el.dataset.kind;
  }

  get text(): string | null {
    return this.el.hidden ? null : this.el.textContent;
  }

  /** The answer to one request: `done` when it worked, else `failed: the server's sentence`. */
  report(result: ApiResult<unknown>, done: string, failed = "Not set"): boolean {
    if (sessionLost(result, this.onUnauthorized)) return false;
    if (result.ok) this.show(done, "info");
    else this.show(`${failed}: ${result.error}`, "error");
    return result.ok;
  }
}

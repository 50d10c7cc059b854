import type { ApiClient, ApiResult } from "../ApiClient.js";
import { byId, say } from "../dom.js";

/**
 * START and STOP, the only commands a console user has (no manual drive, ARCHITECTURE.md §1). A refusal
 * (409) is shown prominently with the cleaner's sentence, e.g. why the robot cannot start now.
 */
export class CommandBar {
  private readonly start = byId("start", HTMLButtonElement);
  private readonly stop = byId("stop", HTMLButtonElement);
  private readonly message = byId("cmd-message", HTMLElement);
  private readonly abort = new AbortController();

  constructor(
    private readonly api: ApiClient,
    private readonly onUnauthorized: () => void,
  ) {}

  bind(): void {
    const { signal } = this.abort;
    this.start.addEventListener("click", () => void this.send("start"), { signal });
    this.stop.addEventListener("click", () => void this.send("stop"), { signal });
    say(this.message, null);
  }

  unbind(): void {
    this.abort.abort();
  }

  private async send(cmd: "start" | "stop"): Promise<void> {
    this.start.disabled = true;
    this.stop.disabled = true;
    try {
      const result = await this.api.command(cmd);
      this.report(cmd, result);
    } finally {
      this.start.disabled = false;
      this.stop.disabled = false;
    }
  }

  private report(cmd: "start" | "stop", result: Awaited<ReturnType<ApiClient["command"]>>): void {
    if (isUnauthorized(result)) return this.onUnauthorized();
    const word = cmd.toUpperCase();
    if (!result.ok) return this.show(`${word} failed: ${result.error}`, "error");
    if (result.value.accepted) return this.show(`${word} accepted`, "info");
    this.show(`${word} refused: ${result.value.reason}`, "error");
  }

  private show(text: string, kind: "info" | "error"): void {
    say(this.message, text);
    this.message.dataset.kind = kind;
  }
}

function isUnauthorized(result: ApiResult<unknown>): boolean {
  return !result.ok && result.status === 401;
}

import type { Clock } from "../../../shared/clock.js";
import { HUE_ERROR } from "./hueApi.js";
import type { HueRestClient } from "./HueRestClient.js";

export interface PairOptions {
  client: HueRestClient;
  clock: Clock;
  /** `<application>#<device>`, see deviceType() */
  devicetype: string;
  /** how long to wait for the link button (Hue: a press opens a 30 s window) */
  timeoutMs?: number;
  /** clock ms between two attempts while the button is not pressed */
  retryMs?: number;
  /** told before every wait, with its length: the CLI prints "press the link button", tests move time */
  onWait?: (ms: number, attempt: number) => void;
}

export type PairResult = { ok: true; username: string; clientkey?: string } | { ok: false; error: string };

/**
 * The Hue v1 link-button flow: `POST /api {"devicetype"}` answers error 101 "link button not pressed" until
 * someone presses the bridge's button; then it answers `[{"success":{"username":…}}]`. Retries on 101 until
 * `timeoutMs`; any other answer ends it at once with a sentence saying why.
 */
export async function pairBridge(opts: PairOptions): Promise<PairResult> {
  const timeoutMs = opts.timeoutMs ?? 30_000;
  const retryMs = opts.retryMs ?? 1000;
  const deadline = opts.clock.now() + timeoutMs;
  for (let attempt = 1; ; attempt++) {
    const r = await opts.client.createUser(opts.devicetype);
    if (r.kind === "results") {
      const username = r.successes.get("username");
      if (typeof username === "string") {
        const clientkey = r.successes.get("clientkey");
        return { ok: true, username, ...(typeof clientkey === "string" ? { clientkey } : {}) };
      }
      const error = r.errors[0];
      if (!error) return { ok: false, error: "the bridge answered an empty list" };
      if (error.type !== HUE_ERROR.linkButtonNotPressed)
        return { ok: false, error: `the bridge refused: Hue error ${error.type}, ${error.description}` };
    } else if (r.kind === "network" || r.kind === "timeout") {
      return {
        ok: false,
        error: `cannot reach the bridge (${r.kind === "network" ? r.reason : "no answer"})`,
      };
    } else if (r.kind === "http") {
      return { ok: false, error: `the bridge answered HTTP ${r.status}; is this a Hue bridge?` };
    } else {
      return { ok: false, error: "the answer is not a Hue v1 answer; is this a Hue bridge?" };
    }
    const left = deadline - opts.clock.now();
    if (left <= 0)
      return {
        ok: false,
        error: `the link button was not pressed within ${Math.round(timeoutMs / 1000)} s (Hue error 101)`,
      };
    const wait = Math.min(retryMs, left);
    opts.onWait?.(wait, attempt);
    await new Promise<void>((resolve) => opts.clock.timeout(wait, resolve));
  }
}

import { HueResultListSchema, type HueError } from "./hueApi.js";

/** What one bridge answer means, whatever it was (pure: status and body text in, a value out). */
export type HueAnswer =
  /** a v1 result list: what succeeded (address → value) and what failed, in the bridge's order */
  | { kind: "results"; successes: Map<string, unknown>; errors: HueError[] }
  /** a resource (GET): the JSON object */
  | { kind: "resource"; value: Record<string, unknown> }
  /** an HTTP status other than 200: 429 and 503 say "later", with Retry-After when the server gave one */
  | { kind: "http"; status: number; retryAfterMs: number | null }
  /** 200 but not a Hue answer: not JSON, or JSON of the wrong shape */
  | { kind: "bad"; reason: string };

/**
 * Read a bridge answer. Hue v1 reports errors with HTTP 200 and a list of `{"error":…}` items, so the status
 * alone says nothing; a GET that fails (unauthorized user) answers a list too, where success is an object.
 */
export function parseHueResponse(status: number, body: string, retryAfter?: string | null): HueAnswer {
  if (status !== 200) return { kind: "http", status, retryAfterMs: parseRetryAfter(retryAfter) };
  let data: unknown;
  try {
    data = JSON.parse(body);
  } catch {
    return { kind: "bad", reason: `not JSON: ${JSON.stringify(body.slice(0, 60))}` };
  }
  if (Array.isArray(data)) {
    const list = HueResultListSchema.safeParse(data);
    if (!list.success) return { kind: "bad", reason: "a list, but not of Hue success/error items" };
    const successes = new Map<string, unknown>();
    const errors: HueError[] = [];
    for (const item of list.data) {
      if ("error" in item) errors.push(item.error);
      else for (const [address, value] of Object.entries(item.success)) successes.set(address, value);
    }
    return { kind: "results", successes, errors };
  }
  if (typeof data === "object" && data !== null)
    return { kind: "resource", value: data as Record<string, unknown> };
  return { kind: "bad", reason: `unexpected JSON ${JSON.stringify(data)?.slice(0, 60)}` };
}

/** RFC 9110 §10.2.3: delay-seconds or an HTTP date; only the seconds form is honoured (bridges have no clock sync). */
export function parseRetryAfter(value: string | null | undefined): number | null {
  if (!value || !/^\d{1,6}$/.test(value.trim())) return null;
  return Number(value.trim()) * 1000;
}

/** One sentence for people about a Hue error, with what to do about the usual ones. */
export function describeHueError(error: HueError, light: string): string {
  switch (error.type) {
    case 1:
      return "the bridge refuses the user (Hue error 1, unauthorized user): set HUE_USERNAME to a user `npm run hue:pair` created";
    case 3:
      return `the bridge has no light ${light} (Hue error 3, ${error.description}): check HUE_LIGHT`;
    case 7:
      return `the bridge refused a value (Hue error 7, ${error.description})`;
    case 201:
      return `the bridge refused a change while the lamp is off (Hue error 201, ${error.description})`;
    default:
      return `Hue error ${error.type}: ${error.description}`;
  }
}

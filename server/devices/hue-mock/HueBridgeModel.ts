import { randomBytes } from "node:crypto";
import type { Clock } from "../../../shared/clock.js";
import { hueError, type HueError, type HueResultItem } from "../hue/hueApi.js";
import { applyLightState, type MockLightState } from "./lightState.js";

export interface MockLight {
  id: string;
  name: string;
  state: MockLightState;
}

/** What the bridge answers: HTTP status, JSON body, extra headers. */
export interface BridgeReply {
  status: number;
  body: unknown;
  headers?: Record<string, string>;
}

/** A failure the next matching requests meet, for tests of the adapter's error handling. */
export type BridgeFault =
  /** answer this HTTP status instead (429 with Retry-After, 503 …) */
  | { kind: "status"; status: number; retryAfterS?: number }
  /** a light-state PUT answers this Hue error for the whole request */
  | { kind: "hueError"; type: 1 | 3 | 901 }
  /** a light-state PUT answers this Hue error for `param` (not applied); the other parameters are judged as usual */
  | { kind: "hueError"; type: 7 | 201; param: string };

export interface HueBridgeModelOptions {
  clock: Clock;
  /** users already whitelisted (the embedded bridge whitelists HUE_USERNAME) */
  whitelist?: string[];
  lights?: Array<{ id: string; name: string }>;
  /** how long a link-button press lets POST /api create users (Hue: 30 s) */
  linkWindowMs?: number;
  /** answer 429 to a light's 11th command within one second of clock time (the bridge's own limit, made loud) */
  strictRateLimit?: boolean;
  /** makes generated usernames reproducible in tests */
  randomHex?: (bytes: number) => string;
}

const DEFAULT_LIGHTS = [
  { id: "1", name: "DDR cleaning lamp" },
  { id: "2", name: "Hue color lamp 2" },
  { id: "3", name: "Hue color lamp 3" },
];

/**
 * The state and rules of a Hue bridge (v1 API subset), pure: request in, reply out, time from the injected
 * clock. MockHueBridge puts it behind HTTP. Users, lights, the link button, the per-light rate limit and
 * injected faults live here, so the conformance table can be checked without timing.
 */
export class HueBridgeModel {
  readonly lights = new Map<string, MockLight>();
  private readonly users = new Map<string, string>();
  private linkUntil = -Infinity;
  private faults: BridgeFault[] = [];
  private readonly recent = new Map<string, number[]>();
  private readonly listeners: Array<() => void> = [];

  constructor(private readonly opts: HueBridgeModelOptions) {
    for (const u of opts.whitelist ?? []) this.users.set(u, "ddr-cleaner#embedded");
    for (const { id, name } of opts.lights ?? DEFAULT_LIGHTS)
      this.lights.set(id, {
        id,
        name,
        state: {
          on: false,
          bri: 254,
          hue: 8418,
          sat: 140,
          ct: 366,
          xy: [0.4573, 0.41],
          alert: "none",
          effect: "none",
          colormode: "ct",
          reachable: true,
        },
      });
  }

  /** called after every change a console should show: a light's state, the link button */
  onChange(fn: () => void): void {
    this.listeners.push(fn);
  }

  pressLinkButton(): void {
    this.linkUntil = this.opts.clock.now() + (this.opts.linkWindowMs ?? 30_000);
    this.changed();
  }

  get linkButtonPressed(): boolean {
    return this.opts.clock.now() <= this.linkUntil;
  }

  isWhitelisted(user: string): boolean {
    return this.users.has(user);
  }

  /** the next requests meet these faults, one each, in order */
  inject(...faults: BridgeFault[]): void {
    this.faults.push(...faults);
  }

  /** a light the bridge cannot reach keeps accepting commands (as a real bridge does) but says reachable false */
  setReachable(id: string, reachable: boolean): void {
    const light = this.lights.get(id);
    if (light) light.state.reachable = reachable;
    this.changed();
  }

  /** One request. `path` starts with /api; `body` is the raw text (Hue judges invalid JSON itself). */
  handle(method: string, path: string, body: string | undefined): BridgeReply {
    const statusFault = this.faults[0]?.kind === "status" ? this.faults.shift() : undefined;
    if (statusFault?.kind === "status")
      return {
        status: statusFault.status,
        body: { error: `HTTP ${statusFault.status}` },
        headers:
          statusFault.retryAfterS === undefined ? {} : { "retry-after": String(statusFault.retryAfterS) },
      };
    const parts = path.replace(/\/+$/, "").split("/").slice(2).map(decodeURIComponent);
    const [user, ...rest] = parts;
    if (user === undefined)
      return method === "POST" ? this.createUser(body) : list(hueError.methodNotAvailable(method, "/"));
    const address = `/${rest.join("/")}`;
    if (!this.users.has(user)) return list(hueError.unauthorizedUser(address));
    const [collection, id, sub, ...more] = rest;
    if (collection === undefined)
      return method === "GET" ? ok(this.fullState()) : list(hueError.methodNotAvailable(method, "/"));
    if (collection === "config" && id === undefined) return this.config(method, body);
    if (collection !== "lights" || more.length > 0) return list(hueError.resourceNotAvailable(address));
    if (id === undefined)
      return method === "GET" ? ok(this.allLights()) : list(hueError.methodNotAvailable(method, address));
    const light = this.lights.get(id);
    if (!light) return list(hueError.resourceNotAvailable(`/lights/${id}`));
    if (sub === undefined)
      return method === "GET" ? ok(lightJson(light)) : list(hueError.methodNotAvailable(method, address));
    if (sub !== "state") return list(hueError.resourceNotAvailable(address));
    if (method !== "PUT") return list(hueError.methodNotAvailable(method, address));
    return this.putState(light, body);
  }

  private putState(light: MockLight, body: string | undefined): BridgeReply {
    const address = `/lights/${light.id}/state`;
    if (this.opts.strictRateLimit && this.overLimit(light.id))
      return {
        status: 429,
        body: { error: "too many commands for this light" },
        headers: { "retry-after": "1" },
      };
    const parsed = parseJson(body);
    if (!parsed.ok) return list(hueError.invalidJson(address));
    const hueFault = this.faults[0]?.kind === "hueError" ? this.faults.shift() : undefined;
    let forced: { param: string; type: 7 | 201 } | undefined;
    if (hueFault?.kind === "hueError") {
      if ("param" in hueFault) forced = { param: hueFault.param, type: hueFault.type };
      else if (hueFault.type === 1) return list(hueError.unauthorizedUser(address));
      else if (hueFault.type === 3) return list(hueError.resourceNotAvailable(`/lights/${light.id}`));
      else return list(hueError.internalError(address, 0));
    }
    const result = applyLightState(light.state, address, parsed.value, forced);
    light.state = result.state;
    if (result.changed) this.changed();
    return ok(result.items);
  }

  private createUser(body: string | undefined): BridgeReply {
    const parsed = parseJson(body);
    if (!parsed.ok) return list(hueError.invalidJson(""));
    const value = parsed.value;
    if (typeof value !== "object" || value === null || Array.isArray(value) || !("devicetype" in value))
      return list(hueError.missingParameters(""));
    const { devicetype, generateclientkey } = value as { devicetype: unknown; generateclientkey?: unknown };
    if (typeof devicetype !== "string" || devicetype.length === 0 || devicetype.length > 40)
      return list(hueError.invalidValue("/devicetype", devicetype, "devicetype"));
    if (!this.linkButtonPressed) return list(hueError.linkButtonNotPressed());
    const hex = this.opts.randomHex ?? ((n: number) => randomBytes(n).toString("hex"));
    const username = hex(20);
    this.users.set(username, devicetype);
    const success: Record<string, string> = { username };
    if (generateclientkey === true) success.clientkey = hex(16).toUpperCase();
    return ok([{ success }]);
  }

  /** GET the bridge's (small) config; PUT {"linkbutton":true} is v1's virtual link-button press */
  private config(method: string, body: string | undefined): BridgeReply {
    if (method === "GET") return ok(this.configJson());
    if (method !== "PUT") return list(hueError.methodNotAvailable(method, "/config"));
    const parsed = parseJson(body);
    if (!parsed.ok) return list(hueError.invalidJson("/config"));
    const value = parsed.value;
    if (
      typeof value !== "object" ||
      value === null ||
      Array.isArray(value) ||
      Object.keys(value).length === 0
    )
      return list(hueError.missingParameters("/config"));
    const items: HueResultItem[] = [];
    for (const [key, v] of Object.entries(value)) {
      const at = `/config/${key}`;
      if (key !== "linkbutton") items.push({ error: hueError.parameterNotAvailable(at, key) });
      else if (v !== true) items.push({ error: hueError.invalidValue(at, v, key) });
      else {
        this.pressLinkButton();
        items.push({ success: { [at]: true } });
      }
    }
    return ok(items);
  }

  private overLimit(id: string): boolean {
    const now = this.opts.clock.now();
    const times = (this.recent.get(id) ?? []).filter((t) => t > now - 1000);
    times.push(now);
    this.recent.set(id, times);
    return times.length > 10;
  }

  private allLights(): Record<string, unknown> {
    return Object.fromEntries([...this.lights.values()].map((l) => [l.id, lightJson(l)]));
  }

  private configJson(): Record<string, unknown> {
    return {
      name: "DDR mock bridge",
      modelid: "BSB002",
      bridgeid: "001788FFFE0DD201",
      apiversion: "1.16.0",
      swversion: "1916000000",
      linkbutton: this.linkButtonPressed,
      whitelist: Object.fromEntries([...this.users].map(([u, name]) => [u, { name }])),
    };
  }

  private fullState(): Record<string, unknown> {
    return { lights: this.allLights(), config: this.configJson() };
  }

  private changed(): void {
    for (const fn of this.listeners) fn();
  }
}

function ok(body: unknown): BridgeReply {
  return { status: 200, body };
}

/** Hue v1: errors are HTTP 200 with a list of error items. */
function list(...errors: HueError[]): BridgeReply {
  return ok(errors.map((error) => ({ error })));
}

function parseJson(text: string | undefined): { ok: true; value: unknown } | { ok: false } {
  try {
    return { ok: true, value: JSON.parse(text ?? "") as unknown };
  } catch {
    return { ok: false };
  }
}

function lightJson(light: MockLight): Record<string, unknown> {
  return {
    state: { ...light.state, mode: "homeautomation" },
    type: "Extended color light",
    name: light.name,
    modelid: "LCT015",
    manufacturername: "Signify Netherlands B.V.",
    productname: "Hue color lamp",
    uniqueid: `00:17:88:01:00:dd:00:0${light.id}-0b`,
    swversion: "1.88.1",
  };
}

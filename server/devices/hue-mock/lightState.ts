import { hueError, type HueError, type HueResultItem } from "../hue/hueApi.js";

export interface MockLightState {
  on: boolean;
  bri: number;
  hue: number;
  sat: number;
  ct: number;
  xy: [number, number];
  alert: "none" | "select" | "lselect";
  effect: "none" | "colorloop";
  colormode: "hs" | "ct" | "xy";
  reachable: boolean;
}

const int = (min: number, max: number) => (v: unknown) =>
  Number.isInteger(v) && (v as number) >= min && (v as number) <= max;
const unit = (v: unknown) => typeof v === "number" && v >= 0 && v <= 1;

/** Hue v1 "Set light state": each parameter's valid values. */
const RULES: Record<string, (v: unknown) => boolean> = {
  on: (v) => typeof v === "boolean",
  bri: int(1, 254),
  hue: int(0, 65535),
  sat: int(0, 254),
  ct: int(153, 500),
  xy: (v) => Array.isArray(v) && v.length === 2 && v.every(unit),
  alert: (v) => v === "none" || v === "select" || v === "lselect",
  effect: (v) => v === "none" || v === "colorloop",
  transitiontime: int(0, 65535),
};

/** Hue error 201: these cannot change while the light is (and stays) off. */
const NEEDS_ON = new Set(["bri", "hue", "sat", "ct", "xy", "effect"]);

/**
 * Apply one PUT body to a light's state the way a bridge does: parameter by parameter, in the body's order,
 * one success or error item each; valid parameters are applied even when others fail. `forced` makes one
 * parameter fail with the given error (fault injection for tests).
 */
export function applyLightState(
  state: MockLightState,
  address: string,
  body: unknown,
  forced?: { param: string; type: 7 | 201 },
): { state: MockLightState; items: HueResultItem[]; changed: boolean } {
  if (typeof body !== "object" || body === null || Array.isArray(body) || Object.keys(body).length === 0)
    return { state, items: [{ error: hueError.missingParameters(address) }], changed: false };
  const entries = Object.entries(body as Record<string, unknown>);
  const next: MockLightState = { ...state, xy: [...state.xy] };
  const wantsOn = entries.find(([k]) => k === "on")?.[1];
  const targetOn = typeof wantsOn === "boolean" ? wantsOn : state.on;
  const items: HueResultItem[] = [];
  for (const [param, value] of entries) {
    const at = `${address}/${param}`;
    const error = judge(param, value, at, targetOn, forced);
    if (error) {
      items.push({ error });
      continue;
    }
    apply(next, param, value);
    items.push({ success: { [at]: value } });
  }
  const changed = JSON.stringify(next) !== JSON.stringify(state);
  return { state: changed ? next : state, items, changed };
}

function judge(
  param: string,
  value: unknown,
  at: string,
  targetOn: boolean,
  forced: { param: string; type: 7 | 201 } | undefined,
): HueError | null {
  if (forced?.param === param)
    return forced.type === 7 ? hueError.invalidValue(at, value, param) : hueError.deviceIsOff(at, param);
  const rule = RULES[param];
  if (!rule) return hueError.parameterNotAvailable(at, param);
  if (!rule(value)) return hueError.invalidValue(at, value, param);
  if (!targetOn && NEEDS_ON.has(param)) return hueError.deviceIsOff(at, param);
  return null;
}

/** Setting a colour parameter switches the light to that parameter's colour mode (Hue v1 `colormode`). */
const COLOR_MODE: Record<"hue" | "sat" | "ct" | "xy", MockLightState["colormode"]> = {
  hue: "hs",
  sat: "hs",
  ct: "ct",
  xy: "xy",
};

function apply(s: MockLightState, param: string, value: unknown): void {
  switch (param) {
    case "on":
      s.on = value as boolean;
      return;
    case "bri":
      s.bri = value as number;
      return;
    case "hue":
    case "sat":
    case "ct":
      s[param] = value as number;
      s.colormode = COLOR_MODE[param];
      return;
    case "xy":
      s.xy = [...(value as [number, number])];
      s.colormode = COLOR_MODE.xy;
      return;
    case "alert":
      // A bridge runs select/lselect and then reports "none" again; the mock reports it until the next command.
      s.alert = value as MockLightState["alert"];
      return;
    case "effect":
      s.effect = value as MockLightState["effect"];
      return;
    default:
      return; // transitiontime shapes the change, it is not state
  }
}

import { z } from "zod";

/**
 * The Philips Hue v1 (CLIP) REST API facts both sides of the lamp rely on: the HueRestClient reads them, the
 * MockHueBridge answers with them. Hue v1 quirks that shape everything here:
 * - errors come with HTTP 200, as a list: `[{"error":{"type":7,"address":"/lights/1/state/bri",
 *   "description":"invalid value, 300, for parameter, bri"}}]`;
 * - a PUT is judged parameter by parameter: one list item per parameter, `success` or `error`, in the order
 *   of the body, and the valid parameters are applied even when others fail;
 * - a bridge takes about 10 light commands per second; beyond that it queues, drops or (behind proxies) 429s.
 */
export const HUE_ERROR = {
  unauthorizedUser: 1,
  invalidJson: 2,
  resourceNotAvailable: 3,
  methodNotAvailable: 4,
  missingParameters: 5,
  parameterNotAvailable: 6,
  invalidValue: 7,
  linkButtonNotPressed: 101,
  deviceIsOff: 201,
  internalError: 901,
} as const;

export interface HueError {
  type: number;
  address: string;
  description: string;
}

export type HueResultItem = { success: Record<string, unknown> } | { error: HueError };

/** The error items a bridge answers with, worded as a bridge words them. */
export const hueError = {
  unauthorizedUser: (address: string): HueError => ({ type: 1, address, description: "unauthorized user" }),
  invalidJson: (address: string): HueError => ({
    type: 2,
    address,
    description: "body contains invalid json",
  }),
  resourceNotAvailable: (address: string): HueError => ({
    type: 3,
    address,
    description: `resource, ${address}, not available`,
  }),
  methodNotAvailable: (method: string, address: string): HueError => ({
    type: 4,
    address,
    description: `method, ${method}, not available for resource, ${address}`,
  }),
  missingParameters: (address: string): HueError => ({
    type: 5,
    address,
    description: "invalid/missing parameters in body",
  }),
  parameterNotAvailable: (address: string, param: string): HueError => ({
    type: 6,
    address,
    description: `parameter, ${param}, not available`,
  }),
  invalidValue: (address: string, value: unknown, param: string): HueError => ({
    type: 7,
    address,
    description: `invalid value, ${typeof value === "string" ? value : JSON.stringify(value)}, for parameter, ${param}`,
  }),
  linkButtonNotPressed: (): HueError => ({ type: 101, address: "", description: "link button not pressed" }),
  deviceIsOff: (address: string, param: string): HueError => ({
    type: 201,
    address,
    description: `parameter, ${param}, is not modifiable. Device is set to off.`,
  }),
  internalError: (address: string, code: number): HueError => ({
    type: 901,
    address,
    description: `Internal error, ${code}`,
  }),
} as const;

/** The state parameters this system sends and the mock accepts (Hue v1 "Set light state"). */
export interface HueLightStateBody {
  on?: boolean;
  bri?: number;
  hue?: number;
  sat?: number;
  ct?: number;
  xy?: [number, number];
  alert?: "none" | "select" | "lselect";
  effect?: "none" | "colorloop";
  transitiontime?: number;
}

const ErrorItemSchema = z.object({
  error: z.object({ type: z.number().int(), address: z.string(), description: z.string() }),
});
const SuccessItemSchema = z.object({ success: z.record(z.string(), z.unknown()) });
export const HueResultListSchema = z.array(z.union([SuccessItemSchema, ErrorItemSchema]));

/** The part of `GET /api/{user}/lights/{id}` this system reads. */
export const HueLightSchema = z.looseObject({
  name: z.string(),
  state: z.looseObject({ on: z.boolean(), bri: z.number().optional(), reachable: z.boolean().optional() }),
});
export type HueLight = z.infer<typeof HueLightSchema>;

/** `devicetype` is `<application>#<device>`, at most 40 characters (application ≤ 20, device ≤ 19). */
export function deviceType(host: string): string {
  const device = host.replace(/[^A-Za-z0-9 _.-]/g, "").slice(0, 19) || "host";
  return `ddr-cleaner#${device}`;
}

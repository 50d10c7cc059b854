import { afterAll, beforeAll, beforeEach, describe, expect, it } from "vitest";
import type { MockLightState } from "../../../server/devices/hue-mock/lightState.js";
import { MockHueBridge } from "../../../server/devices/hue-mock/MockHueBridge.js";
import { VirtualClock } from "../../../shared/clock.js";
import { silentLogger } from "../../../shared/logger.js";

const USER = "1028d66426293e821ecfd9ef1a0731df";

interface Row {
  name: string;
  method: string;
  path: string;
  body?: string;
  status?: number;
  response: unknown;
}

const e = (type: number, address: string, description: string) => [{ error: { type, address, description } }];

/**
 * Conformance: requests and the answers a Hue bridge (v1 API) gives them, over real HTTP. Hue v1 answers its
 * errors with HTTP 200 and a list; each row is one request on a fresh bridge whose light 1 is off.
 */
const TABLE: Row[] = [
  {
    name: "GET /api",
    method: "GET",
    path: "/api",
    response: e(4, "/", "method, GET, not available for resource, /"),
  },
  {
    name: "POST /api before the link button",
    method: "POST",
    path: "/api",
    body: '{"devicetype":"ddr-cleaner#lab"}',
    response: e(101, "", "link button not pressed"),
  },
  {
    name: "POST /api without devicetype",
    method: "POST",
    path: "/api",
    body: "{}",
    response: e(5, "", "invalid/missing parameters in body"),
  },
  {
    name: "POST /api with a devicetype over 40 characters",
    method: "POST",
    path: "/api",
    body: JSON.stringify({ devicetype: "x".repeat(41) }),
    response: e(7, "/devicetype", `invalid value, ${"x".repeat(41)}, for parameter, devicetype`),
  },
  {
    name: "POST /api with broken JSON",
    method: "POST",
    path: "/api",
    body: "{devicetype",
    response: e(2, "", "body contains invalid json"),
  },
  {
    name: "an unknown user",
    method: "GET",
    path: "/api/nobody/lights",
    response: e(1, "/lights", "unauthorized user"),
  },
  {
    name: "an unknown user's PUT",
    method: "PUT",
    path: "/api/nobody/lights/1/state",
    body: '{"on":true}',
    response: e(1, "/lights/1/state", "unauthorized user"),
  },
  {
    name: "an unknown light",
    method: "GET",
    path: `/api/${USER}/lights/99`,
    response: e(3, "/lights/99", "resource, /lights/99, not available"),
  },
  {
    name: "PUT to an unknown light",
    method: "PUT",
    path: `/api/${USER}/lights/99/state`,
    body: '{"on":true}',
    response: e(3, "/lights/99", "resource, /lights/99, not available"),
  },
  {
    name: "an unknown resource",
    method: "GET",
    path: `/api/${USER}/sensors`,
    response: e(3, "/sensors", "resource, /sensors, not available"),
  },
  {
    name: "POST to a light",
    method: "POST",
    path: `/api/${USER}/lights/1`,
    body: "{}",
    response: e(4, "/lights/1", "method, POST, not available for resource, /lights/1"),
  },
  {
    name: "GET a light's state resource",
    method: "GET",
    path: `/api/${USER}/lights/1/state`,
    response: e(4, "/lights/1/state", "method, GET, not available for resource, /lights/1/state"),
  },
  {
    name: "on with brightness",
    method: "PUT",
    path: `/api/${USER}/lights/1/state`,
    body: '{"on":true,"bri":167}',
    response: [{ success: { "/lights/1/state/on": true } }, { success: { "/lights/1/state/bri": 167 } }],
  },
  {
    name: "off",
    method: "PUT",
    path: `/api/${USER}/lights/1/state`,
    body: '{"on":false}',
    response: [{ success: { "/lights/1/state/on": false } }],
  },
  {
    name: "bri out of range",
    method: "PUT",
    path: `/api/${USER}/lights/1/state`,
    body: '{"on":true,"bri":300}',
    response: [
      { success: { "/lights/1/state/on": true } },
      {
        error: {
          type: 7,
          address: "/lights/1/state/bri",
          description: "invalid value, 300, for parameter, bri",
        },
      },
    ],
  },
  {
    name: "bri while off",
    method: "PUT",
    path: `/api/${USER}/lights/1/state`,
    body: '{"bri":100}',
    response: e(201, "/lights/1/state/bri", "parameter, bri, is not modifiable. Device is set to off."),
  },
  {
    name: "colour and alert on the way on",
    method: "PUT",
    path: `/api/${USER}/lights/1/state`,
    body: '{"on":true,"hue":46920,"sat":254,"ct":153,"alert":"select","transitiontime":0}',
    response: [
      { success: { "/lights/1/state/on": true } },
      { success: { "/lights/1/state/hue": 46920 } },
      { success: { "/lights/1/state/sat": 254 } },
      { success: { "/lights/1/state/ct": 153 } },
      { success: { "/lights/1/state/alert": "select" } },
      { success: { "/lights/1/state/transitiontime": 0 } },
    ],
  },
  {
    name: "out-of-range colour values",
    method: "PUT",
    path: `/api/${USER}/lights/1/state`,
    body: '{"on":true,"hue":70000,"sat":-1,"ct":600,"alert":"on"}',
    response: [
      { success: { "/lights/1/state/on": true } },
      {
        error: {
          type: 7,
          address: "/lights/1/state/hue",
          description: "invalid value, 70000, for parameter, hue",
        },
      },
      {
        error: {
          type: 7,
          address: "/lights/1/state/sat",
          description: "invalid value, -1, for parameter, sat",
        },
      },
      {
        error: {
          type: 7,
          address: "/lights/1/state/ct",
          description: "invalid value, 600, for parameter, ct",
        },
      },
      {
        error: {
          type: 7,
          address: "/lights/1/state/alert",
          description: "invalid value, on, for parameter, alert",
        },
      },
    ],
  },
  {
    name: "an unknown parameter",
    method: "PUT",
    path: `/api/${USER}/lights/1/state`,
    body: '{"disco":true}',
    response: e(6, "/lights/1/state/disco", "parameter, disco, not available"),
  },
  {
    name: "broken JSON to a light",
    method: "PUT",
    path: `/api/${USER}/lights/1/state`,
    body: "{on:",
    response: e(2, "/lights/1/state", "body contains invalid json"),
  },
  {
    name: "an empty state",
    method: "PUT",
    path: `/api/${USER}/lights/1/state`,
    body: "{}",
    response: e(5, "/lights/1/state", "invalid/missing parameters in body"),
  },
  {
    name: "a config parameter the mock has not",
    method: "PUT",
    path: `/api/${USER}/config`,
    body: '{"name":"x"}',
    response: e(6, "/config/name", "parameter, name, not available"),
  },
];

describe("MockHueBridge conformance (Hue v1 over HTTP)", () => {
  let bridge: MockHueBridge;
  let clock: VirtualClock;
  let fresh: string;

  beforeAll(async () => {
    clock = new VirtualClock(0);
    bridge = new MockHueBridge({
      host: "127.0.0.1",
      port: 0,
      clock,
      logger: silentLogger,
      whitelist: [USER],
    });
    await bridge.start();
    fresh = JSON.stringify([...bridge.model.lights.values()].map((l) => l.state));
  });
  afterAll(async () => {
    await bridge.stop();
  });
  beforeEach(() => {
    const states = JSON.parse(fresh) as MockLightState[];
    [...bridge.model.lights.values()].forEach((light, i) => (light.state = states[i] ?? light.state));
  });

  it.each(TABLE)("$name: $method $path", async (row) => {
    const res = await fetch(bridge.url + row.path, { method: row.method, body: row.body });
    expect(res.status).toBe(row.status ?? 200);
    expect(res.headers.get("content-type")).toMatch(/^application\/json/);
    expect(await res.json()).toEqual(row.response);
  });

  it("lists the lights and shows one, as GET /lights and /lights/{id} do", async () => {
    await fetch(`${bridge.url}/api/${USER}/lights/1/state`, { method: "PUT", body: '{"on":true,"bri":100}' });
    const all = (await (await fetch(`${bridge.url}/api/${USER}/lights`)).json()) as Record<
      string,
      { name: string }
    >;
    expect(Object.keys(all)).toEqual(["1", "2", "3"]);
    const one = (await (await fetch(`${bridge.url}/api/${USER}/lights/1`)).json()) as Record<string, unknown>;
    expect(one).toMatchObject({
      type: "Extended color light",
      name: "DDR cleaning lamp",
      state: { on: true, bri: 100, reachable: true, alert: "none", colormode: "ct" },
    });
    expect(all["1"]).toEqual(one);
  });

  it("pairs after the link button: REST press, POST /api, then the new user is whitelisted", async () => {
    const pressed = await fetch(`${bridge.url}/linkbutton`, { method: "POST" });
    expect(await pressed.json()).toEqual({ linkbutton: true });
    const res = await fetch(`${bridge.url}/api`, {
      method: "POST",
      body: '{"devicetype":"ddr-cleaner#lab","generateclientkey":true}',
    });
    const [item] = (await res.json()) as Array<{ success: { username: string; clientkey: string } }>;
    expect(item?.success.username).toMatch(/^[0-9a-f]{40}$/);
    expect(item?.success.clientkey).toMatch(/^[0-9A-F]{32}$/);
    const lights = await fetch(`${bridge.url}/api/${item?.success.username}/lights`);
    expect(Object.keys((await lights.json()) as object)).toEqual(["1", "2", "3"]);
    const config = (await (await fetch(`${bridge.url}/api/${USER}/config`)).json()) as {
      whitelist: Record<string, { name: string }>;
    };
    expect(config.whitelist[item?.success.username ?? ""]).toEqual({ name: "ddr-cleaner#lab" });
    clock.advance(30_001);
  });

  it("accepts a body whatever its content type, and refuses oversized ones", async () => {
    const res = await fetch(`${bridge.url}/api/${USER}/lights/2/state`, {
      method: "PUT",
      headers: { "content-type": "text/plain" },
      body: '{"on":true}',
    });
    expect(await res.json()).toEqual([{ success: { "/lights/2/state/on": true } }]);
    const big = await fetch(`${bridge.url}/api/${USER}/lights/2/state`, {
      method: "PUT",
      body: `{"on":true,"x":"${"a".repeat(20_000)}"}`,
    });
    expect(big.status).toBe(413);
  });

  it("answers 429 with Retry-After when told to, then normally again", async () => {
    bridge.model.inject({ kind: "status", status: 429, retryAfterS: 1 });
    const limited = await fetch(`${bridge.url}/api/${USER}/lights/1`);
    expect(limited.status).toBe(429);
    expect(limited.headers.get("retry-after")).toBe("1");
    expect((await fetch(`${bridge.url}/api/${USER}/lights/1`)).status).toBe(200);
  });

  it("stops listening on stop and comes back on the same port", async () => {
    const url = bridge.url;
    await bridge.stop();
    await expect(fetch(`${url}/api/${USER}/lights/1`)).rejects.toThrow();
    await bridge.start();
    expect(bridge.url).toBe(url);
    expect((await fetch(`${url}/api/${USER}/lights/1`)).status).toBe(200);
  });
});

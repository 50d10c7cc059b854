import { describe, expect, it } from "vitest";
import { applyLightState, type MockLightState } from "../../../../../server/devices/hue-mock/lightState.js";

const A = "/lights/1/state";
const off: MockLightState = {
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
};
const on: MockLightState = { ...off, on: true };

const ok = (param: string, value: unknown) => ({ success: { [`${A}/${param}`]: value } });
const err = (type: number, param: string, description: string) => ({
  error: { type, address: `${A}/${param}`, description },
});

/** Hue v1 "Set light state": one item per parameter, in body order; valid ones applied even when others fail. */
describe("applyLightState", () => {
  it.each([
    ["on", off, { on: true, bri: 167 }, [ok("on", true), ok("bri", 167)], { on: true, bri: 167 }],
    ["off", on, { on: false }, [ok("on", false)], { on: false }],
    ["bri 0", on, { bri: 0 }, [err(7, "bri", "invalid value, 0, for parameter, bri")], {}],
    ["bri 255", on, { bri: 255 }, [err(7, "bri", "invalid value, 255, for parameter, bri")], {}],
    ["bri 1.5", on, { bri: 1.5 }, [err(7, "bri", "invalid value, 1.5, for parameter, bri")], {}],
    ["bri text", on, { bri: "high" }, [err(7, "bri", "invalid value, high, for parameter, bri")], {}],
    ["hue 65535", on, { hue: 65535 }, [ok("hue", 65535)], { hue: 65535, colormode: "hs" }],
    ["hue 65536", on, { hue: 65536 }, [err(7, "hue", "invalid value, 65536, for parameter, hue")], {}],
    ["sat 255", on, { sat: 255 }, [err(7, "sat", "invalid value, 255, for parameter, sat")], {}],
    ["ct 152", on, { ct: 152 }, [err(7, "ct", "invalid value, 152, for parameter, ct")], {}],
    ["ct 500", on, { ct: 500 }, [ok("ct", 500)], { ct: 500, colormode: "ct" }],
    ["ct 501", on, { ct: 501 }, [err(7, "ct", "invalid value, 501, for parameter, ct")], {}],
    ["xy", on, { xy: [0.3, 0.3] }, [ok("xy", [0.3, 0.3])], { xy: [0.3, 0.3], colormode: "xy" }],
    [
      "xy out of 0..1",
      on,
      { xy: [1.2, 0.3] },
      [err(7, "xy", "invalid value, [1.2,0.3], for parameter, xy")],
      {},
    ],
    ["alert lselect", on, { alert: "lselect" }, [ok("alert", "lselect")], { alert: "lselect" }],
    [
      "alert blink",
      on,
      { alert: "blink" },
      [err(7, "alert", "invalid value, blink, for parameter, alert")],
      {},
    ],
    [
      "transitiontime",
      on,
      { on: false, transitiontime: 4 },
      [ok("on", false), ok("transitiontime", 4)],
      { on: false },
    ],
    [
      "transitiontime -1",
      on,
      { transitiontime: -1 },
      [err(7, "transitiontime", "invalid value, -1, for parameter, transitiontime")],
      {},
    ],
    [
      "unknown parameter",
      on,
      { sparkle: true },
      [err(6, "sparkle", "parameter, sparkle, not available")],
      {},
    ],
    ["on as text", off, { on: "yes" }, [err(7, "on", "invalid value, yes, for parameter, on")], {}],
    [
      "bri while off",
      off,
      { bri: 100 },
      [err(201, "bri", "parameter, bri, is not modifiable. Device is set to off.")],
      {},
    ],
    [
      "hue while off",
      off,
      { hue: 100 },
      [err(201, "hue", "parameter, hue, is not modifiable. Device is set to off.")],
      {},
    ],
    [
      "bri while turning off",
      on,
      { on: false, bri: 5 },
      [ok("on", false), err(201, "bri", "parameter, bri, is not modifiable. Device is set to off.")],
      { on: false },
    ],
    [
      "a bad value does not stop the good ones",
      off,
      { on: true, bri: 999 },
      [ok("on", true), err(7, "bri", "invalid value, 999, for parameter, bri")],
      { on: true, bri: 254 },
    ],
  ])("%s", (_name, state, body, items, changes) => {
    const r = applyLightState(state, A, body);
    expect(r.items).toEqual(items);
    expect(r.state).toEqual({ ...state, ...changes });
    expect(r.changed).toBe(
      Object.keys(changes).some(
        (k) =>
          JSON.stringify(changes[k as keyof typeof changes]) !==
          JSON.stringify(state[k as keyof MockLightState]),
      ),
    );
  });

  it.each([[{}], [[]], [null], ["on"], [3]])("refuses %j with error 5 on the whole state", (body) => {
    expect(applyLightState(on, A, body).items).toEqual([
      { error: { type: 5, address: A, description: "invalid/missing parameters in body" } },
    ]);
  });

  it("can be made to fail one parameter (fault injection), still applying the rest", () => {
    const r = applyLightState(off, A, { on: true, bri: 200 }, { param: "bri", type: 201 });
    expect(r.items).toEqual([
      ok("on", true),
      err(201, "bri", "parameter, bri, is not modifiable. Device is set to off."),
    ]);
    expect(r.state).toMatchObject({ on: true, bri: 254 });
  });

  it("does not touch the state it was given", () => {
    const before = JSON.stringify(off);
    applyLightState(off, A, { on: true, bri: 10, xy: [0.1, 0.2] });
    expect(JSON.stringify(off)).toBe(before);
  });
});

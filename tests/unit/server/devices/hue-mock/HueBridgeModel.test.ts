import { describe, expect, it } from "vitest";
import { HueBridgeModel } from "../../../../../server/devices/hue-mock/HueBridgeModel.js";
import { VirtualClock } from "../../../../../shared/clock.js";

const USER = "whitelisted-user";

function bridge(opts: Partial<ConstructorParameters<typeof HueBridgeModel>[0]> = {}) {
  const clock = new VirtualClock(0);
  let n = 0;
  const model = new HueBridgeModel({
    clock,
    whitelist: [USER],
    randomHex: (b) => String(++n).padStart(b * 2, "0"),
    ...opts,
  });
  return { clock, model };
}

const put = (m: HueBridgeModel, body: unknown, light = "1") =>
  m.handle("PUT", `/api/${USER}/lights/${light}/state`, JSON.stringify(body));

describe("HueBridgeModel", () => {
  it("creates users only within 30 s of a link-button press", () => {
    const { clock, model } = bridge();
    const ask = () => model.handle("POST", "/api", JSON.stringify({ devicetype: "ddr-cleaner#lab" }));
    expect(ask().body).toEqual([
      { error: { type: 101, address: "", description: "link button not pressed" } },
    ]);
    model.pressLinkButton();
    clock.advance(30_000);
    const created = ask().body as Array<{ success: { username: string } }>;
    const username = created[0]?.success.username ?? "";
    expect(username).toHaveLength(40);
    expect(model.isWhitelisted(username)).toBe(true);
    clock.advance(1);
    expect(ask().body).toEqual([
      { error: { type: 101, address: "", description: "link button not pressed" } },
    ]);
  });

  it("presses the link button through PUT /config {linkbutton:true}, as v1 allows a whitelisted user", () => {
    const { model } = bridge();
    expect(model.handle("PUT", `/api/${USER}/config`, '{"linkbutton":true}').body).toEqual([
      { success: { "/config/linkbutton": true } },
    ]);
    expect(model.linkButtonPressed).toBe(true);
  });

  it("tells its listeners about lamp changes and button presses, not about refused commands", () => {
    const { model } = bridge();
    let changes = 0;
    model.onChange(() => changes++);
    put(model, { on: true });
    put(model, { bri: 0 });
    model.pressLinkButton();
    expect(changes).toBe(2);
  });

  it("in strict mode answers 429 to a light's 11th command within a second, and again after it", () => {
    const { clock, model } = bridge({ strictRateLimit: true });
    const statuses = [];
    for (let i = 0; i < 11; i++) {
      statuses.push(put(model, { on: i % 2 === 0 }).status);
      clock.advance(50);
    }
    expect(statuses.slice(0, 10)).toEqual(Array(10).fill(200));
    expect(statuses[10]).toBe(429);
    expect(put(model, { on: true }, "2").status).toBe(200); // per light
    clock.advance(1000);
    expect(put(model, { on: true }).status).toBe(200);
  });

  it("at 10 commands per second never limits", () => {
    const { clock, model } = bridge({ strictRateLimit: true });
    for (let i = 0; i < 50; i++) {
      expect(put(model, { on: i % 2 === 0 }).status).toBe(200);
      clock.advance(100);
    }
  });

  it("meets injected faults in order, one request each", () => {
    const { model } = bridge();
    model.inject(
      { kind: "status", status: 429, retryAfterS: 2 },
      { kind: "hueError", type: 201, param: "bri" },
    );
    expect(put(model, { on: true, bri: 10 })).toEqual({
      status: 429,
      body: { error: "HTTP 429" },
      headers: { "retry-after": "2" },
    });
    expect(put(model, { on: true, bri: 10 }).body).toEqual([
      { success: { "/lights/1/state/on": true } },
      {
        error: {
          type: 201,
          address: "/lights/1/state/bri",
          description: "parameter, bri, is not modifiable. Device is set to off.",
        },
      },
    ]);
    expect(put(model, { bri: 10 }).body).toEqual([{ success: { "/lights/1/state/bri": 10 } }]);
  });

  it("keeps accepting commands for a light it cannot reach, and says so", () => {
    const { model } = bridge();
    model.setReachable("1", false);
    expect(put(model, { on: true }).body).toEqual([{ success: { "/lights/1/state/on": true } }]);
    expect(model.handle("GET", `/api/${USER}/lights/1`, undefined).body).toMatchObject({
      state: { on: true, reachable: false },
    });
  });
});

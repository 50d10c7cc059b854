import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { startTestSystem, TEST_PASSWORD, type TestSystem } from "../../helpers/testSystem.js";

type HueAnswer = Array<{ success?: { username: string }; error?: { type: number } }>;

/** Pairing with the embedded mock bridge through the console's button (issue 6), over real HTTP. */
describe("the console's link-button press", () => {
  let t: TestSystem;
  let bridgeUrl: string;
  const pair = async () => {
    const res = await fetch(`${bridgeUrl}/api`, {
      method: "POST",
      headers: { "content-type": "application/json" },
      body: JSON.stringify({ devicetype: "ddr-cleaner#test" }),
    });
    return (await res.json()) as HueAnswer;
  };

  beforeAll(async () => {
    t = await startTestSystem();
    const port = t.system.ports.hueMock;
    if (!port) throw new Error("no embedded mock bridge");
    bridgeUrl = `http://127.0.0.1:${port}`;
    expect((await t.api.login("admin", TEST_PASSWORD)).status).toBe(200);
  });
  afterAll(async () => {
    await t?.stop();
  });

  it("refuses pairing (error 101) until the button is pressed in the console, then pairs", async () => {
    expect((await pair())[0]?.error?.type).toBe(101);
    const press = await t.api.json<{ pressed: boolean }>("POST", "/api/devices/hue/linkbutton");
    expect(press).toEqual({ status: 202, body: { pressed: true } });
    await t.settle();
    const answer = await pair();
    expect(answer[0]?.success?.username).toMatch(/^[\w-]{10,}$/);
  });

  it("needs the CSRF token", async () => {
    const res = await t.api.request("POST", "/api/devices/hue/linkbutton", undefined, {
      "x-csrf-token": "forged",
    });
    expect(res.status).toBe(403);
  });
});

import { describe, expect, it } from "vitest";
import { deviceType } from "../../../../../server/devices/hue/hueApi.js";
import {
  describeHueError,
  parseHueResponse,
  parseRetryAfter,
} from "../../../../../server/devices/hue/parseHueResponse.js";

describe("parseHueResponse", () => {
  it("reads a success list into address → value, keeping errors apart (Hue judges each parameter)", () => {
    const body = JSON.stringify([
      { success: { "/lights/1/state/on": true } },
      {
        error: {
          type: 7,
          address: "/lights/1/state/bri",
          description: "invalid value, 300, for parameter, bri",
        },
      },
    ]);
    const r = parseHueResponse(200, body);
    expect(r.kind).toBe("results");
    if (r.kind !== "results") return;
    expect([...r.successes]).toEqual([["/lights/1/state/on", true]]);
    expect(r.errors).toEqual([
      { type: 7, address: "/lights/1/state/bri", description: "invalid value, 300, for parameter, bri" },
    ]);
  });

  it("reads errors that arrive with HTTP 200 as errors, not successes", () => {
    const r = parseHueResponse(
      200,
      '[{"error":{"type":1,"address":"/lights","description":"unauthorized user"}}]',
    );
    expect(r).toMatchObject({ kind: "results", errors: [{ type: 1 }] });
    if (r.kind === "results") expect(r.successes.size).toBe(0);
  });

  it.each([
    [
      200,
      '{"state":{"on":false},"name":"lamp"}',
      { kind: "resource", value: { state: { on: false }, name: "lamp" } },
    ],
    [429, "", { kind: "http", status: 429, retryAfterMs: null }],
    [503, "busy", { kind: "http", status: 503, retryAfterMs: null }],
    [200, "<html>router login</html>", { kind: "bad" }],
    [200, '[{"hello":1}]', { kind: "bad" }],
    [200, "42", { kind: "bad" }],
  ])("HTTP %i %s", (status, body, expected) => {
    expect(parseHueResponse(status, body)).toMatchObject(expected);
  });

  it("honours Retry-After in seconds", () => {
    expect(parseHueResponse(429, "", "2")).toEqual({ kind: "http", status: 429, retryAfterMs: 2000 });
    expect(parseRetryAfter("Wed, 21 Oct 2015 07:28:00 GMT")).toBeNull();
    expect(parseRetryAfter(" 1 ")).toBe(1000);
    expect(parseRetryAfter("-1")).toBeNull();
  });

  it("says what to do about the usual errors", () => {
    expect(describeHueError({ type: 1, address: "/lights", description: "unauthorized user" }, "1")).toMatch(
      /HUE_USERNAME.*hue:pair/,
    );
    expect(
      describeHueError(
        { type: 3, address: "/lights/9", description: "resource, /lights/9, not available" },
        "9",
      ),
    ).toMatch(/no light 9.*HUE_LIGHT/);
    expect(describeHueError({ type: 901, address: "/", description: "Internal error, 0" }, "1")).toBe(
      "Hue error 901: Internal error, 0",
    );
  });

  it("builds a devicetype within Hue's 40 characters from any host name", () => {
    expect(deviceType("lab-pc")).toBe("ddr-cleaner#lab-pc");
    expect(deviceType("a-very-long-host-name-of-a-lab-machine.example.org").length).toBeLessThanOrEqual(40);
    expect(deviceType("ü/#")).toBe("ddr-cleaner#host");
  });
});

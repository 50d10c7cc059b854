import http from "node:http";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { startTestSystem, TEST_PASSWORD, type TestSystem } from "../../helpers/testSystem.js";
import { upgradeStatus } from "./harness.js";

interface Answer {
  status: number;
  headers: http.IncomingHttpHeaders;
  body: string;
}

/** A request with a Host header of our choosing (what a rebound DNS name makes the victim's browser send). */
function get(port: number, path: string, host: string): Promise<Answer> {
  return new Promise((resolve, reject) => {
    const req = http.request({ host: "127.0.0.1", port, path, headers: { host } }, (res) => {
      let body = "";
      res.setEncoding("utf8");
      res.on("data", (c: string) => (body += c));
      res.on("end", () => resolve({ status: res.statusCode ?? 0, headers: res.headers, body }));
    });
    req.once("error", reject);
    req.end();
  });
}

/**
 * DNS rebinding (issue 15): the console answers only to the host names it is configured for. The whole
 * system on 127.0.0.1 (as every test helper runs it) with the default list, and with ALLOWED_HOSTS set.
 */
describe("the console's Host check", () => {
  let t: TestSystem;
  let port: number;
  beforeAll(async () => {
    t = await startTestSystem();
    port = t.system.ports.http;
  });
  afterAll(async () => {
    await t.stop();
  });

  it("refuses a foreign Host with 421 naming the host and ALLOWED_HOSTS, on the API and the pages", async () => {
    for (const path of ["/api/health", "/", "/login", "/api/session"]) {
      const res = await get(port, path, `evil.example:${port}`);
      expect(res.status, path).toBe(421);
      expect(JSON.parse(res.body), path).toEqual({
        error: `this console does not answer to host "evil.example:${port}"; add it to ALLOWED_HOSTS to reach it by that name`,
      });
    }
  });

  it("answers its local names and addresses", async () => {
    for (const host of [`127.0.0.1:${port}`, `localhost:${port}`, `[::1]:${port}`, "localhost"])
      expect((await get(port, "/api/health", host)).status, host).toBe(200);
  });

  it("marks every API answer Cache-Control: no-store", async () => {
    for (const path of ["/api/health", "/api/session", "/api/openapi.json", "/api/nowhere"]) {
      const res = await get(port, path, `127.0.0.1:${port}`);
      expect(res.headers["cache-control"], path).toBe("no-store");
    }
  });

  it("refuses the MQTT WebSocket upgrade under a foreign Host, even with a live session cookie", async () => {
    expect((await t.api.login("admin", TEST_PASSWORD)).status).toBe(200);
    const cookie = t.api.cookieHeader();
    const wsUrl = `ws://127.0.0.1:${port}/mqtt`;
    expect(await upgradeStatus(wsUrl, { host: `127.0.0.1:${port}`, cookie })).toBe(101);
    expect(await upgradeStatus(wsUrl, { host: `evil.example:${port}`, cookie })).toBe(401);
  });

  it("with ALLOWED_HOSTS, answers exactly the names listed", async () => {
    const other = await startTestSystem({ allowedHosts: ["cleaner.home", "192.168.1.20", "127.0.0.1"] });
    try {
      const p = other.system.ports.http;
      expect((await get(p, "/api/health", `cleaner.home:${p}`)).status).toBe(200);
      expect((await get(p, "/api/health", "CLEANER.HOME")).status).toBe(200);
      expect((await get(p, "/api/health", "192.168.1.20")).status).toBe(200);
      expect((await get(p, "/api/health", `localhost:${p}`)).status).toBe(421);
    } finally {
      await other.stop();
    }
  });
});

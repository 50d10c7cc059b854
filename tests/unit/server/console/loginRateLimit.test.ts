import http from "node:http";
import type { AddressInfo } from "node:net";
import express from "express";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { LoginBodySchema } from "../../../../shared/api.js";
import { VirtualClock } from "../../../../shared/clock.js";
import { silentLogger } from "../../../../shared/logger.js";
import { DeviceCookies } from "../../../../server/console/DeviceCookies.js";
import { errorHandler, parseBody } from "../../../../server/console/errors.js";
import { loginRateLimit } from "../../../../server/console/loginRateLimit.js";

/**
 * The login limiters in front of a stand-in for the password check ("right" is the password), so the
 * counting can be tried at speed; tests/integration/console/auth.test.ts tries them on the real login.
 */
/** An app with the limiters in front of the stand-in, on a random port; also its URL's attempt helpers. */
async function startLoginApp(clock: VirtualClock, devices: DeviceCookies, maxKeys?: number) {
  const app = express();
  app.set("trust proxy", true); // lets each request say its address in X-Forwarded-For
  app.use(express.json());
  const limiters = loginRateLimit({ clock, logger: silentLogger, devices, ...(maxKeys ? { maxKeys } : {}) });
  app.post("/login", ...limiters, (req, res) => {
    // the real route's first step: a malformed body is a 400 before any password is checked
    const { username, password } = parseBody(LoginBodySchema, req.body);
    if (password === "right") devices.issue(req, res, username);
    res.status(password === "right" ? 200 : 401).json({});
  });
  app.use(errorHandler(silentLogger));
  const server = http.createServer(app);
  await new Promise<void>((resolve) => server.listen(0, "127.0.0.1", resolve));
  const url = `http://127.0.0.1:${(server.address() as AddressInfo).port}/login`;
  const attempt = async (ip: string, username: string, password = "wrong", cookie?: string) => {
    const res = await fetch(url, {
      method: "POST",
      headers: { "content-type": "application/json", "x-forwarded-for": ip, ...(cookie ? { cookie } : {}) },
      body: JSON.stringify({ username, password }),
    });
    const device = /ddr\.dev=([^;]+)/.exec(res.headers.get("set-cookie") ?? "")?.[1];
    return { status: res.status, retryAfter: res.headers.get("retry-after"), device };
  };
  const status = async (...args: Parameters<typeof attempt>) => (await attempt(...args)).status;
  const close = () => new Promise((resolve) => server.close(resolve));
  return { attempt, status, close };
}

describe("loginRateLimit", () => {
  const clock = new VirtualClock(1_000_000);
  const devices = new DeviceCookies("a-secret-for-the-unit-test-only-0123456789");
  let app: Awaited<ReturnType<typeof startLoginApp>>;

  beforeAll(async () => {
    app = await startLoginApp(clock, devices);
  });
  afterAll(async () => {
    await app.close();
  });

  const attempt = (...args: Parameters<typeof app.attempt>) => app.attempt(...args);
  const status = (...args: Parameters<typeof app.status>) => app.status(...args);

  it("allows five failures per username from any addresses, then 429 until the window passes", async () => {
    for (let i = 0; i < 5; i++) expect((await attempt(`10.0.0.${i}`, "alice")).status).toBe(401);
    const limited = await attempt("10.0.0.99", "alice", "right");
    expect(limited).toEqual({ status: 429, retryAfter: "900", device: undefined });
    expect((await attempt("10.0.0.99", "ALICE ")).status).toBe(429); // one account, whatever the case
    expect((await attempt("10.0.0.99", "bob", "right")).status).toBe(200);
    clock.advance(10 * 60_000);
    expect((await attempt("10.0.0.99", "alice")).retryAfter).toBe("300");
    clock.advance(5 * 60_000);
    expect((await attempt("10.0.0.99", "alice", "right")).status).toBe(200);
  });

  it("allows twenty failures per address across usernames", async () => {
    for (let i = 0; i < 20; i++) expect((await attempt("192.0.2.7", `user${i}`)).status).toBe(401);
    expect((await attempt("192.0.2.7", "fresh-name", "right")).status).toBe(429);
    expect((await attempt("192.0.2.8", "fresh-name", "right")).status).toBe(200);
  });

  it("does not count successful logins", async () => {
    for (let i = 0; i < 10; i++) expect((await attempt("198.51.100.1", "carol", "right")).status).toBe(200);
    for (let i = 0; i < 5; i++) expect((await attempt("198.51.100.1", "carol")).status).toBe(401);
    expect((await attempt("198.51.100.1", "carol")).status).toBe(429);
  });

  it("lets a browser with the user's device cookie past the account's lock, and limits that cookie by itself", async () => {
    const device = (await attempt("203.0.113.1", "dave", "right")).device;
    expect(device).toBeDefined();
    const cookie = `ddr.dev=${device}`;
    for (let i = 0; i < 5; i++) expect(await status(`203.0.113.${10 + i}`, "dave")).toBe(401);
    expect(await status("203.0.113.50", "dave", "right")).toBe(429); // a new browser: held back
    expect(await status("203.0.113.1", "dave", "right", cookie)).toBe(200); // the owner's browser
    expect(await status("203.0.113.1", "eve", "right", cookie)).toBe(200); // another account: its own rules
    // a forged or another user's cookie is no device cookie
    expect(await status("203.0.113.2", "dave", "right", `ddr.dev=${device}x`)).toBe(429);
    const erin = (await attempt("203.0.113.3", "erin", "right")).device;
    expect(await status("203.0.113.3", "dave", "right", `ddr.dev=${erin}`)).toBe(429);
    // the cookie's own failures: 10, then it is limited too (the address has room: 20)
    for (let i = 0; i < 10; i++) expect(await status("203.0.113.1", "dave", "wrong", cookie)).toBe(401);
    expect(await status("203.0.113.1", "dave", "right", cookie)).toBe(429);
  });
});

describe("loginRateLimit, full of failing usernames (maxKeys)", () => {
  it("holds a new username back, lets the owner's browser in, and keeps the counts that are there", async () => {
    const clock = new VirtualClock(0);
    const devices = new DeviceCookies("another-secret-for-the-unit-test-only-0123456");
    const app = await startLoginApp(clock, devices, 4);
    try {
      const device = (await app.attempt("10.1.0.1", "admin", "right")).device;
      // successful logins hold no window: four new names log in, the store stays empty
      for (let i = 0; i < 4; i++) expect(await app.status(`10.1.1.${i}`, `user${i}`, "right")).toBe(200);
      // four addresses fail with four names: the username store is full
      for (let i = 0; i < 4; i++) expect(await app.status(`10.2.0.${i}`, `guess${i}`)).toBe(401);
      const held = await app.attempt("10.3.0.1", "operator", "right");
      expect(held.status).toBe(429);
      expect(held.retryAfter).toBe("900");
      expect(await app.status("10.3.0.2", "admin", "right", `ddr.dev=${device}`)).toBe(200);
      // a name already counted goes on counting (not wiped by the flood): guess0 has 4 more before 429
      for (let i = 0; i < 4; i++) expect(await app.status(`10.4.0.${i}`, "guess0")).toBe(401);
      expect(await app.status("10.4.0.9", "guess0")).toBe(429);
      clock.advance(15 * 60_000);
      expect(await app.status("10.3.0.1", "operator", "right")).toBe(200);
    } finally {
      await app.close();
    }
  });

  // A malformed body (here an empty password) is refused before any password is checked, at no hashing
  // cost: had it counted, a few hundred addresses could fill the username store in seconds and hold every
  // new name back (429) for as long as they kept it full.
  it("counts no malformed attempt (400): junk bodies cannot fill the store", async () => {
    const clock = new VirtualClock(0);
    const devices = new DeviceCookies("a-third-secret-for-the-unit-test-only-012345");
    const app = await startLoginApp(clock, devices, 4);
    try {
      for (let i = 0; i < 30; i++) expect(await app.status("10.5.0.1", `junk${i}`, "")).toBe(400);
      expect(await app.status("10.5.0.2", "operator", "right")).toBe(200);
      // nor did they use up the tries of the address that sent them
      for (let i = 0; i < 4; i++) expect(await app.status("10.5.0.1", "alice")).toBe(401);
    } finally {
      await app.close();
    }
  });
});

import http from "node:http";
import { afterEach, describe, expect, it } from "vitest";
import type { LoginCheck } from "../../../server/console/ConsoleApp.js";
import { ApiClient } from "../../helpers/ApiClient.js";
import { eventually } from "../../helpers/eventually.js";
import { ADMIN_PASSWORD, startConsoleSystem, type ConsoleSystem } from "./harness.js";

interface Answer {
  status: number;
  retryAfter: string | undefined;
}

/** POST /api/login from a loopback address of our choosing (127.0.0.0/8 is all this machine's). */
function loginFrom(url: string, from: string, username: string, password: string): Promise<Answer> {
  const body = JSON.stringify({ username, password });
  const { hostname, port } = new URL(url);
  return new Promise((resolve, reject) => {
    const req = http.request(
      {
        host: hostname,
        port,
        path: "/api/login",
        method: "POST",
        localAddress: from,
        headers: { "content-type": "application/json", "content-length": Buffer.byteLength(body) },
      },
      (res) => {
        res.resume();
        res.on("end", () =>
          resolve({
            status: res.statusCode ?? 0,
            retryAfter: res.headers["retry-after"],
          }),
        );
      },
    );
    req.once("error", reject);
    req.end(body);
  });
}

/**
 * The password checks of the real console, held until the test lets each one go: the test, not the speed
 * of a hash, decides how many run at once and in which order they finish.
 */
function heldChecks() {
  const held: Array<() => void> = [];
  const wrap =
    (check: LoginCheck): LoginCheck =>
    async (name, password) => {
      await new Promise<void>((resolve) => held.push(resolve));
      return check(name, password);
    };
  const releaseOne = () => held.shift()?.();
  return { held, wrap, releaseOne };
}

describe("login under attack (issue 15)", () => {
  let t: ConsoleSystem | null = null;
  afterEach(async () => {
    await t?.stop();
    t = null;
  });

  it("a flood of wrong logins: 2 hashes at once, 8 waiting, the rest 503 with Retry-After; a real login gets through", async () => {
    const checks = heldChecks();
    t = await startConsoleSystem({}, { wrapLoginCheck: checks.wrap });
    const url = t.url;
    const answers: Answer[] = [];
    const flood = (n: number, offset: number) =>
      Array.from({ length: n }, (_, i) =>
        loginFrom(url, `127.0.1.${offset + i}`, `guess${offset + i}`, "wrong").then((a) => {
          answers.push(a);
          return a;
        }),
      );
    const first = flood(30, 1);
    const busy = () => answers.filter((a) => a.status === 503).length;
    await eventually(() => busy() === 20 && checks.held.length === 2, "20 refusals and 2 running hashes");
    expect(answers.every((a) => a.status === 503 && a.retryAfter === "5")).toBe(true);

    // one hash finishes: its slot goes to the first waiting login; the real one takes the free place in line
    checks.releaseOne();
    await eventually(
      () => answers.length === 21 && checks.held.length === 2,
      "the first wrong login answered",
    );
    const owner = loginFrom(url, "127.0.0.1", "admin", ADMIN_PASSWORD);
    const more = flood(5, 100); // the line is full again: refused at once, without hashing
    await eventually(() => busy() === 25, "the later flood refused");

    while (answers.length < 35 || checks.held.length > 0) {
      checks.releaseOne();
      await new Promise<void>((resolve) => setImmediate(resolve));
    }
    expect((await owner).status).toBe(200);
    const all = await Promise.all([...first, ...more]);
    expect(all.filter((a) => a.status === 401)).toHaveLength(10);
    expect(all.filter((a) => a.status === 503)).toHaveLength(25);
  });

  it("an attacker guessing the admin's password from many addresses is held back; the owner's known browser still logs in", async () => {
    t = await startConsoleSystem();
    const url = t.url;
    // the owner logged in from this browser before (and logged out): it keeps its device cookie
    const browser = new ApiClient(url);
    expect((await browser.login("admin", ADMIN_PASSWORD)).status).toBe(200);
    expect(browser.cookie("ddr.dev")).toBeDefined();
    expect((await browser.request("POST", "/api/logout")).status).toBe(200);

    const guesses: Answer[] = [];
    for (let i = 0; i < 40; i++)
      guesses.push(await loginFrom(url, `127.0.2.${i + 1}`, "admin", `guess-${i}`));
    expect(guesses.slice(0, 5).map((g) => g.status)).toEqual([401, 401, 401, 401, 401]);
    // from the sixth on, every guess is refused before any password is checked, wherever it comes from
    expect(guesses.slice(5).every((g) => g.status === 429 && Number(g.retryAfter) > 0)).toBe(true);
    // even the right password from a browser never seen is held back while the account is under attack
    expect((await loginFrom(url, "127.0.2.200", "admin", ADMIN_PASSWORD)).status).toBe(429);

    // the owner's browser is not locked out
    const again = await browser.login("admin", ADMIN_PASSWORD);
    expect(again.status).toBe(200);
    expect((await browser.json("GET", "/api/session")).status).toBe(200);
  });
});

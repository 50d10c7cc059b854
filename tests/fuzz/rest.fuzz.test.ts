import fc from "fast-check";
import type { z } from "zod";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import {
  ClockBodySchema,
  LoginBodySchema,
  NewUserBodySchema,
  ThermometerBodySchema,
  UserUpdateBodySchema,
} from "../../shared/api.js";
import { rejectedInput } from "../../shared/rejectedInput.js";
import { RuntimeSettingsSchema } from "../../shared/settings.js";
import { ROBOT_ID_RE } from "../../shared/topics.js";
import type { ApiClient } from "../helpers/ApiClient.js";
import { ADMIN_PASSWORD, startConsoleSystem, type ConsoleSystem } from "../integration/console/harness.js";
import { fuzzParams, fuzzTimeout } from "./fuzzConfig.js";
import {
  BIG,
  hostileBytes,
  hostileJson,
  namesField,
  nearMiss,
  prototypePolluted,
  type NearMiss,
  VALID_SETTINGS,
} from "./hostile.js";

/**
 * The console's REST API over real HTTP against the whole system: arbitrary bodies, content types and
 * path parameters on every route that changes something answer 4xx with a JSON error that says what is
 * wrong (the field, for a near miss), never 5xx; each such answer is counted in /api/health; and what the
 * API shows (settings, users, the robot's state) is the same afterwards.
 */
const CONTENT_TYPES = [
  "application/json",
  "application/json; charset=utf-8",
  "application/json; charset=latin1",
  "APPLICATION/JSON",
  "text/plain",
  "application/x-www-form-urlencoded",
  "multipart/form-data; boundary=x",
  "application/vnd.api+json",
  "%%%",
  null,
] as const;
/** How the body is sent; `encoding` sets Content-Encoding over bytes that are not so encoded. */
const framing = fc.record({
  contentType: fc.oneof(
    { weight: 4, arbitrary: fc.constant("application/json") },
    fc.constantFrom(...CONTENT_TYPES),
  ),
  encoding: fc.oneof(
    { weight: 6, arbitrary: fc.constant(null) },
    fc.constantFrom("gzip", "deflate", "br", "x-zip"),
  ),
});
type Framing = { contentType: string | null; encoding: string | null };

interface Sent {
  status: number;
  error: unknown;
  headers: Headers;
}

let t: ConsoleSystem;
let admin: ApiClient;

/** One request with the admin's cookie and CSRF token (or none: `anon`), the body bytes as given. */
async function send(
  method: string,
  path: string,
  body: string | Buffer | undefined,
  how: Framing,
  as: ApiClient | null = admin,
): Promise<Sent> {
  const headers: Record<string, string> = {};
  if (how.contentType !== null) headers["content-type"] = how.contentType;
  if (how.encoding !== null) headers["content-encoding"] = how.encoding;
  if (as) {
    headers.cookie = as.cookieHeader();
    headers["x-csrf-token"] = as.csrfToken;
  }
  const bytes = typeof body === "string" ? Buffer.from(body) : body;
  const res = await fetch(t.url + path, { method, headers, body: bytes && new Uint8Array(bytes) });
  const text = await res.text();
  let json: unknown;
  try {
    json = JSON.parse(text);
  } catch (err) {
    const why = `${method} ${path} → ${res.status} with a body that is not JSON: ${text.slice(0, 200)}`;
    throw new Error(why, { cause: err });
  }
  return { status: res.status, error: (json as { error?: unknown }).error, headers: res.headers };
}

/** Everything the API shows that a refused request must leave as it was. */
async function visibleState(): Promise<unknown> {
  const get = async (path: string) => {
    const r = await admin.json<Record<string, unknown>>("GET", path);
    expect(r.status, `GET ${path}`).toBe(200);
    return r.body;
  };
  const robot = await get("/api/robots/ddr");
  return {
    settings: await get("/api/settings"),
    users: await get("/api/users"),
    robot: { ...robot, ts: 0 },
  };
}

/** A body a route's schema refuses: arbitrary bytes, arbitrary JSON, or a near miss of a valid body. */
function badBodies(
  schema: z.ZodType,
  valid: unknown,
): fc.Arbitrary<{ bytes: Buffer; miss: NearMiss | null }> {
  const refused = (v: unknown) => !schema.safeParse(v).success;
  return fc.oneof(
    hostileBytes.map((bytes) => ({ bytes, miss: null })),
    hostileJson.filter(refused).map((v) => ({ bytes: Buffer.from(JSON.stringify(v) ?? ""), miss: null })),
    {
      weight: 3,
      arbitrary: nearMiss(valid)
        .filter((m) => refused(m.doc))
        .map((miss) => ({ bytes: Buffer.from(JSON.stringify(miss.doc)), miss })),
    },
  );
}

/** The answer to bad input: 4xx with an error sentence; a plain 400 to a near miss names its field. */
function expectRefusal(r: Sent, miss: NearMiss | null, how: Framing): void {
  expect(r.status, JSON.stringify(r.error)).toBeGreaterThanOrEqual(400);
  expect(r.status, JSON.stringify(r.error)).toBeLessThan(500);
  expect(typeof r.error).toBe("string");
  const error = r.error as string;
  expect(error.length).toBeGreaterThan(0);
  expect(error.length).toBeLessThan(2000);
  const plainJson =
    how.encoding === null && /^application\/json(; charset=utf-8)?$/i.test(how.contentType ?? "");
  if (miss && plainJson && r.status === 400 && JSON.stringify(miss.doc).length < 16_000)
    expect(namesField(error, miss), error).toBe(true);
}

/** Send bad input to one route; it is refused, counted, and changes nothing the API shows. */
async function refusedAndUnchanged(
  method: string,
  path: string,
  body: { bytes: Buffer; miss: NearMiss | null },
  how: Framing,
  as: ApiClient | null = admin,
): Promise<void> {
  const before = await visibleState();
  const counted = rejectedInput.snapshot().rest;
  const r = await send(method, path, body.bytes, how, as);
  expectRefusal(r, body.miss, how);
  if ([400, 413, 415].includes(r.status)) expect(rejectedInput.snapshot().rest).toBe(counted + 1);
  expect(prototypePolluted()).toBe(false);
  expect(await visibleState()).toEqual(before);
}

/** A path parameter that is not a valid name/id: URL-encoded as a browser would, or badly percent-encoded. */
const badSegment = (valid: RegExp) =>
  fc.oneof(
    fc
      .oneof(
        fc.string({ maxLength: 80 }),
        fc.string({ unit: "binary", maxLength: 40 }),
        fc.constant("x".repeat(BIG / 10)),
      )
      .filter((s) => s !== "" && !valid.test(s) && s !== "." && s !== "..")
      .map(encodeURIComponent),
    fc.constantFrom("%", "%E0%A4%A", "%ZZ", "a%2", "%C0%AF", "%FF"),
  );

describe("REST bodies, fuzzed", () => {
  beforeAll(async () => {
    t = await startConsoleSystem();
    admin = await t.login();
  });
  afterAll(async () => {
    await t?.stop();
  });

  const RUNS = 30;
  const timeout = fuzzTimeout(RUNS, 300);

  it(
    "POST /api/login: a malformed body is 4xx naming the field, never 401 (it is not a login attempt)",
    async () => {
      await fc.assert(
        fc.asyncProperty(
          badBodies(LoginBodySchema, { username: "admin", password: "pw" }),
          framing,
          async (b, how) => {
            // a new window each time: a refused body counts as a failed login (by design), and a 429 would hide
            // what this property is about
            t.wall.advance(16 * 60_000);
            await refusedAndUnchanged("POST", "/api/login", b, how, null);
          },
        ),
        fuzzParams(RUNS),
      );
      admin = await t.login("admin", ADMIN_PASSWORD);
    },
    timeout,
  );

  it(
    "PUT /api/settings: 4xx naming the field; the settings are unchanged",
    async () => {
      const robot = fc.oneof(
        fc.constant(""),
        badSegment(ROBOT_ID_RE).map((s) => `?robot=${s}`),
      );
      await fc.assert(
        fc.asyncProperty(badBodies(RuntimeSettingsSchema, VALID_SETTINGS), framing, robot, (b, how, query) =>
          // a bad ?robot= is the first thing named
          refusedAndUnchanged("PUT", `/api/settings${query}`, query === "" ? b : { ...b, miss: null }, how),
        ),
        fuzzParams(RUNS),
      );
    },
    timeout,
  );

  it(
    "POST /api/users and PATCH /api/users/{name}: 4xx naming the field; the users are unchanged",
    async () => {
      const valid = { name: "fuzz-user", password: "long-enough-pw", role: "operator" };
      await fc.assert(
        fc.asyncProperty(badBodies(NewUserBodySchema, valid), framing, (b, how) =>
          refusedAndUnchanged("POST", "/api/users", b, how),
        ),
        fuzzParams(RUNS),
      );
      const USERS = ["admin", "nobody"];
      const names = fc.oneof(fc.constantFrom(...USERS), badSegment(/^[A-Za-z0-9._-]{1,64}$/));
      await fc.assert(
        fc.asyncProperty(
          badBodies(UserUpdateBodySchema, { role: "operator" }),
          framing,
          names,
          (b, how, name) =>
            // a bad name in the path is the first thing named
            refusedAndUnchanged(
              "PATCH",
              `/api/users/${name}`,
              USERS.includes(name) ? b : { ...b, miss: null },
              how,
            ),
        ),
        fuzzParams(RUNS),
      );
    },
    2 * timeout,
  );

  it(
    "DELETE /api/users/{name} and POST /api/robots/{id}/start|stop with a bad name or id: 4xx, nothing changes",
    async () => {
      const body = fc.tuple(hostileBytes, framing);
      await fc.assert(
        fc.asyncProperty(badSegment(/^[A-Za-z0-9._-]{1,64}$/), body, (name, [bytes, how]) =>
          refusedAndUnchanged("DELETE", `/api/users/${name}`, { bytes, miss: null }, how),
        ),
        fuzzParams(RUNS),
      );
      await fc.assert(
        fc.asyncProperty(
          badSegment(ROBOT_ID_RE),
          fc.constantFrom("start", "stop"),
          body,
          (id, cmd, [bytes, how]) =>
            refusedAndUnchanged("POST", `/api/robots/${id}/${cmd}`, { bytes, miss: null }, how),
        ),
        fuzzParams(RUNS),
      );
    },
    2 * timeout,
  );

  it(
    "PUT /api/devices/thermometer and /clock: 4xx naming the field; the readings are unchanged",
    async () => {
      await fc.assert(
        fc.asyncProperty(badBodies(ThermometerBodySchema, { value: 20 }), framing, (b, how) =>
          refusedAndUnchanged("PUT", "/api/devices/thermometer", b, how),
        ),
        fuzzParams(RUNS),
      );
      await fc.assert(
        fc.asyncProperty(badBodies(ClockBodySchema, { time: "10:30" }), framing, (b, how) =>
          refusedAndUnchanged("PUT", "/api/devices/clock", b, how),
        ),
        fuzzParams(RUNS),
      );
    },
    2 * timeout,
  );

  it("/api/health shows this process's refusals, and the API still takes a valid request", async () => {
    const res = await fetch(`${t.url}/api/health`);
    expect(res.status).toBe(200);
    const health = (await res.json()) as { rejected: unknown };
    expect(health.rejected).toEqual(rejectedInput.snapshot());
    expect(rejectedInput.snapshot().rest).toBeGreaterThanOrEqual(4 * fuzzParams(RUNS).numRuns);
    const put = await admin.json("PUT", "/api/settings", { ...VALID_SETTINGS, maxTemperature: 24 });
    expect(put).toEqual({ status: 200, body: { ...VALID_SETTINGS, maxTemperature: 24 } });
  });
});

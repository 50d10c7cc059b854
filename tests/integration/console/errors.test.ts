import http from "node:http";
import type { AddressInfo } from "node:net";
import { gzipSync } from "node:zlib";
import express from "express";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { z } from "zod";
import { errorHandler, parseBody } from "../../../server/console/errors.js";
import { rejectedInput } from "../../../shared/rejectedInput.js";
import { RecordingLogger } from "../../helpers/RecordingLogger.js";

/**
 * The console's error middleware over real HTTP, with the body parser the console uses: what the REST
 * fuzzer (tests/fuzz/rest.fuzz.test.ts) found, kept as plain cases. Bodies the parser cannot read are the
 * client's fault (4xx, a sentence, counted as rejected input), never a 500.
 */
const log = new RecordingLogger();
let server: http.Server;
let base: string;
let url: string;

beforeAll(async () => {
  const app = express();
  app.use(express.json({ limit: "16kb" }));
  app.post("/echo", (req, res) => {
    res.json(parseBody(z.object({ value: z.number() }).strict(), req.body));
  });
  app.get("/users/:name", (req, res) => {
    res.json({ name: req.params.name });
  });
  app.use(errorHandler(log));
  server = http.createServer(app);
  await new Promise<void>((resolve) => server.listen(0, "127.0.0.1", resolve));
  base = `http://127.0.0.1:${(server.address() as AddressInfo).port}`;
  url = `${base}/echo`;
});

afterAll(async () => {
  await new Promise<void>((resolve) => server.close(() => resolve()));
});

async function post(body: Uint8Array<ArrayBuffer> | string, headers: Record<string, string>) {
  const res = await fetch(url, { method: "POST", headers, body });
  return { status: res.status, body: (await res.json()) as Record<string, unknown> };
}

describe("errorHandler", () => {
  it.each([
    ["a Content-Encoding the body is not in", { "content-encoding": "gzip" }, '{"value":1}', 400],
    ["an unknown Content-Encoding", { "content-encoding": "x-zip" }, '{"value":1}', 415],
    [
      "a charset JSON cannot be in",
      { "content-type": "application/json; charset=latin1" },
      '{"value":1}',
      415,
    ],
  ])("answers %s with a 4xx naming it, not a 500", async (_what, headers, body, status) => {
    const before = rejectedInput.snapshot().rest;
    const r = await post(body, { "content-type": "application/json", ...headers });
    expect(r.status).toBe(status);
    expect(r.body.error).toMatch(/^the body cannot be read: /);
    expect(rejectedInput.snapshot().rest).toBe(before + 1);
    expect(log.messages("error")).toEqual([]);
  });

  it("answers a path parameter that is not valid percent-encoding with a 400, not a 500", async () => {
    const res = await fetch(`${base}/users/%E0%A4%A`);
    expect(res.status).toBe(400);
    expect(await res.json()).toEqual({ error: "the URL is not valid percent-encoding" });
    expect(log.messages("error")).toEqual([]);
  });

  it("reads a body that really is gzipped", async () => {
    const r = await post(new Uint8Array(gzipSync('{"value":2}')), {
      "content-type": "application/json",
      "content-encoding": "gzip",
    });
    expect(r).toEqual({ status: 200, body: { value: 2 } });
  });

  it("answers a body that is not JSON, or none, with a 400 that says a JSON body is needed", async () => {
    const before = rejectedInput.snapshot().rest;
    expect(await post("value=1", { "content-type": "application/x-www-form-urlencoded" })).toEqual({
      status: 400,
      body: { error: "a JSON body is required (Content-Type: application/json)" },
    });
    expect(await post('{"value":"x"}', { "content-type": "application/json" })).toEqual({
      status: 400,
      body: { error: "value: must be a number (got string)" },
    });
    expect(rejectedInput.snapshot().rest).toBe(before + 2);
  });
});

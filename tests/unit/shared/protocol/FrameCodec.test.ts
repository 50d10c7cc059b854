import { describe, expect, it } from "vitest";
import { encodeFrame, FrameDecoder } from "../../../../shared/protocol/FrameCodec.js";

const a = { type: "moveForward", arg: 300, id: 1 };
const b = { type: "alarm" };
const wire = encodeFrame(a) + encodeFrame(b);

function values(results: ReturnType<FrameDecoder["push"]>): unknown[] {
  return results.map((r) => (r.ok ? r.value : { error: r.error }));
}

describe("FrameCodec", () => {
  it("encodes a frame the 2018 way: ;json;\\n", () => {
    expect(encodeFrame({ type: "webpage-ready", arg: {} })).toBe(';{"type":"webpage-ready","arg":{}};\n');
  });

  it("escapes a ; inside a string, so the frame survives a reader that splits on ;", () => {
    const value = { type: "error", arg: { reason: "a: bad; b: worse" } };
    const text = encodeFrame(value);
    expect(text.slice(1, -2)).not.toContain(";");
    expect(values(new FrameDecoder().push(text))).toEqual([value]);
    expect(JSON.parse(text.split(";")[1] ?? "")).toEqual(value); // the 2018 Java way: readLine().split(";")[1]
  });

  it("decodes several frames in one chunk", () => {
    expect(values(new FrameDecoder().push(wire))).toEqual([a, b]);
  });

  it("reassembles frames split at every possible offset", () => {
    for (let cut = 1; cut < wire.length; cut++) {
      const d = new FrameDecoder();
      expect(values([...d.push(wire.slice(0, cut)), ...d.push(wire.slice(cut))]), `cut at ${cut}`).toEqual([
        a,
        b,
      ]);
      expect(d.pendingChars()).toBe(1); // the trailing newline, trimmed away with the next frame
    }
  });

  it("reassembles frames fed byte by byte", () => {
    const d = new FrameDecoder();
    const out = [...wire].flatMap((ch) => d.push(ch));
    expect(values(out)).toEqual([a, b]);
  });

  it("tolerates whitespace, newlines, CRLF and doubled separators between frames", () => {
    const text = `  \r\n;${JSON.stringify(a)};\r\n\n;;  ;${JSON.stringify(b)};\n`;
    expect(values(new FrameDecoder().push(text))).toEqual([a, b]);
  });

  it("accepts a frame without the leading separator, as the 2018 splitter did", () => {
    expect(values(new FrameDecoder().push(`${JSON.stringify(a)};`))).toEqual([a]);
  });

  it("reports garbage as an error and goes on with the next frame", () => {
    const out = new FrameDecoder().push(`;hello;;{"type":;${encodeFrame(b)}`);
    expect(out).toHaveLength(3);
    expect(out[0]).toMatchObject({ ok: false, error: expect.stringMatching(/^not valid JSON/) as unknown });
    expect(out[1]).toMatchObject({ ok: false });
    expect(out[2]).toEqual({ ok: true, value: b });
  });

  it("keeps a partial frame until its separator arrives", () => {
    const d = new FrameDecoder();
    expect(d.push(';{"type":"alarm"')).toEqual([]);
    expect(d.pendingChars()).toBeGreaterThan(0);
    expect(values(d.push("};"))).toEqual([b]);
  });

  it("bounds its buffer: an oversized frame trickling in is one error, then decoding resumes", () => {
    const d = new FrameDecoder(100);
    const errors = [];
    errors.push(...d.push(';{"x":"'));
    for (let i = 0; i < 50; i++) errors.push(...d.push("0123456789"));
    expect(d.pendingChars()).toBeLessThanOrEqual(100);
    errors.push(...d.push('"};'));
    expect(errors).toEqual([{ ok: false, error: "frame longer than 100 characters, dropped" }]);
    expect(values(d.push(encodeFrame(b)))).toEqual([b]);
  });

  it("rejects an oversized frame that arrives whole in one chunk", () => {
    const big = encodeFrame({ x: "y".repeat(200) });
    const out = new FrameDecoder(100).push(big + encodeFrame(b));
    expect(out).toEqual([
      { ok: false, error: "frame longer than 100 characters, dropped" },
      { ok: true, value: b },
    ]);
  });

  it("defaults to a 64 KiB bound", () => {
    const d = new FrameDecoder();
    const out = d.push(";" + "x".repeat(64 * 1024 + 1));
    expect(out).toHaveLength(1);
    expect(d.pendingChars()).toBe(0);
  });
});

import type { Parsed } from "../validation.js";

/** The 2018 separator: every message is `;` + JSON + `;` (spec/virtual-robot-2018.md §1.2). */
const SEPARATOR = ";";

/** Default bound of a frame, and so of the decoder's buffer. */
export const MAX_FRAME_CHARS = 64 * 1024;

/**
 * One frame as the server writes it: `;{json};\n` (the newline serves the line-reading Java clients). A `;`
 * can only occur inside a JSON string, where it is written as `\u003b`: the same value for any JSON parser,
 * and no reader that splits on `;` (ours, the 2018 ones) ever sees a frame cut in two.
 */
export function encodeFrame(obj: unknown): string {
  return `${SEPARATOR}${JSON.stringify(obj).replaceAll(SEPARATOR, "\\u003b")}${SEPARATOR}\n`;
}

/**
 * Reassembles frames from a stream of text chunks. Like the 2018 server it splits on `;`, trims, and drops
 * what is empty (so `;a;;b;`, `;a;\n;b;` and `a;b;` give a and b); unlike it, it keeps the unfinished tail
 * for the next chunk, so a frame split anywhere — even byte by byte — arrives whole. A frame longer than
 * `maxChars` is reported once and skipped up to the next separator, so the buffer stays bounded.
 */
export class FrameDecoder {
  private buffer = "";
  /** true while skipping the rest of an oversized frame */
  private skipping = false;

  constructor(private readonly maxChars = MAX_FRAME_CHARS) {}

  push(chunk: string): Array<Parsed<unknown>> {
    const out: Array<Parsed<unknown>> = [];
    // Only the new chunk is scanned: a sender trickling bytes must not make each push re-read the buffer.
    const parts = chunk.split(SEPARATOR);
    const last = parts.pop() ?? "";
    const pieces = parts.length === 0 ? [] : [this.buffer + (parts[0] ?? ""), ...parts.slice(1)];
    this.buffer = parts.length === 0 ? this.buffer + last : last;
    for (const piece of pieces) {
      if (this.skipping) {
        this.skipping = false; // this piece is the tail of the oversized frame
        continue;
      }
      if (piece.length > this.maxChars) out.push(this.oversize());
      else {
        const text = piece.trim();
        if (text !== "") out.push(decode(text));
      }
    }
    if (this.buffer.length > this.maxChars) {
      if (!this.skipping) out.push(this.oversize());
      this.skipping = true;
      this.buffer = "";
    }
    return out;
  }

  /** Characters waiting for their closing separator. */
  pendingChars(): number {
    return this.buffer.length;
  }

  private oversize(): Parsed<unknown> {
    return { ok: false, error: `frame longer than ${this.maxChars} characters, dropped` };
  }
}

function decode(text: string): Parsed<unknown> {
  try {
    return { ok: true, value: JSON.parse(text) as unknown };
  } catch (err) {
    return { ok: false, error: `not valid JSON (${(err as Error).message})` };
  }
}

import { z } from "zod";
import { describeZodError, type Parsed } from "../validation.js";
import { encodeFrame } from "./FrameCodec.js";

/**
 * The two dialects one port speaks (ARCHITECTURE.md §4), chosen by the client, never by a setting: a client
 * whose first frame is a hello speaks `modern` (tile units, move-done, ids, every sonar change); any other
 * client is a 2018 one and hears what the 2018 server sent (spec/virtual-robot-2018.md §1).
 */
export type Dialect = "modern" | "2018";

export const PROTOCOL_NAME = "ddr-cleaner";
export const PROTOCOL_VERSION = 1;

/** The same frame both ways: the client's opening, and the server's answer that the switch is made. */
export const HelloSchema = z.looseObject({
  type: z.literal("hello"),
  arg: z.looseObject({
    protocol: z.literal(PROTOCOL_NAME, { error: `must be "${PROTOCOL_NAME}"` }),
    version: z.literal(PROTOCOL_VERSION, { error: `must be ${PROTOCOL_VERSION}` }),
  }),
});
export type Hello = z.infer<typeof HelloSchema>;

export const HELLO: Hello = { type: "hello", arg: { protocol: PROTOCOL_NAME, version: PROTOCOL_VERSION } };

/** `;{"type":"hello","arg":{"protocol":"ddr-cleaner","version":1}};\n`, what a modern client writes first. */
export function encodeHello(): string {
  return encodeFrame(HELLO);
}

/** Whether a decoded frame means to be a hello (its `type` says so), valid or not. */
export function isHelloFrame(value: unknown): boolean {
  return typeof value === "object" && value !== null && (value as { type?: unknown }).type === "hello";
}

/** Validate a hello, or say what is wrong with it: `hello: arg.version: must be 1`. */
export function parseHello(value: unknown): Parsed<Hello> {
  const r = HelloSchema.safeParse(value);
  return r.success
    ? { ok: true, value: r.data }
    : { ok: false, error: `hello: ${describeZodError(r.error)}` };
}

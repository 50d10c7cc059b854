import fc from "fast-check";
import { formatPath } from "../../shared/validation.js";

/**
 * Generators of hostile input, shared by the fuzz suites: arbitrary JSON, arbitrary bytes, and near
 * misses — a valid document with exactly one thing wrong (a field of the wrong type, out of range, missing,
 * one key too many, wrapped in an array) — which get past a careless `typeof` check and so find more bugs
 * than noise does.
 */

export type JsonPath = Array<string | number>;

/** Valid runtime settings (PUT /api/settings, ddr/{robot}/settings): the base of their near misses. */
export const VALID_SETTINGS = {
  maxTemperature: 25,
  window: { from: "07:00", to: "22:00" },
  startDistance: 1,
  sensorTimeoutMs: 10_000,
  blinkMs: 500,
  strategy: "default",
  useMap: true,
};

/** 60 KB: well over any field limit, under MQTT's and the sim's frame limits. */
export const BIG = 60 * 1024;

/** Values that break naive code: extremes, look-alike strings, `__proto__`, empty containers. */
export const oddValue: fc.Arbitrary<unknown> = fc.oneof(
  fc.constantFrom<unknown>(
    null,
    true,
    false,
    0,
    -0,
    -1,
    0.5,
    1e308,
    -1e308,
    5e-324,
    Number.MAX_SAFE_INTEGER + 2,
    -(2 ** 63),
    "",
    " ",
    "NaN",
    "Infinity",
    "-1",
    "1e999",
    "null",
    "true",
    "\u0000",
    "\ud800",
    "🧹",
    "../../etc/passwd",
    "ddr/#",
    ";",
    [],
    {},
    [null],
    { __proto__: null, polluted: true },
    JSON.parse('{"__proto__":{"polluted":true}}') as unknown,
    { constructor: { prototype: { polluted: true } } },
  ),
  fc.constant("x".repeat(BIG)),
  fc.integer(),
  fc.double({ noNaN: true, noDefaultInfinity: true }),
  fc.string({ maxLength: 40 }),
  fc.string({ unit: "binary", maxLength: 40 }),
);

/** `[[[…]]]` or `{"a":{"a":…}}` `depth` levels deep. */
export function nested(depth: number, kind: "array" | "object"): unknown {
  let v: unknown = 0;
  for (let i = 0; i < depth; i++) v = kind === "array" ? [v] : { a: v };
  return v;
}

/** Any JSON value, with the odd ones and deep nesting mixed in. */
export const hostileJson: fc.Arbitrary<unknown> = fc.oneof(
  { weight: 4, arbitrary: fc.jsonValue() },
  { weight: 2, arbitrary: oddValue },
  { weight: 1, arbitrary: fc.dictionary(fc.string({ maxLength: 12 }), oddValue, { maxKeys: 6 }) },
  {
    weight: 1,
    arbitrary: fc
      .tuple(fc.integer({ min: 10, max: 3000 }), fc.constantFrom("array" as const, "object" as const))
      .map(([d, k]) => nested(d, k)),
  },
);

/** Arbitrary bytes, and texts that are almost JSON. */
export const hostileBytes: fc.Arbitrary<Buffer> = fc.oneof(
  fc.uint8Array({ maxLength: 600 }).map((a) => Buffer.from(a)),
  fc.string({ unit: "binary", maxLength: 300 }).map((s) => Buffer.from(s, "utf8")),
  fc.tuple(fc.jsonValue(), fc.nat(), fc.uint8Array({ minLength: 1, maxLength: 4 })).map(([v, at, junk]) => {
    // valid JSON with a few bytes spliced in (invalid UTF-8, a stray brace)
    const text = Buffer.from(JSON.stringify(v) ?? "null", "utf8");
    const cut = at % (text.length + 1);
    return Buffer.concat([text.subarray(0, cut), Buffer.from(junk), text.subarray(cut)]);
  }),
  fc.constantFrom(
    Buffer.alloc(0),
    Buffer.from([0xff, 0xfe, 0x00]),
    Buffer.from("{"),
    Buffer.from('{"a":'),
    Buffer.from("[".repeat(5000)),
    Buffer.from('{"x":1}{"x":2}'),
    Buffer.from("\ufeff{}"),
  ),
);

/** Every path of a JSON document that holds a value (the root excluded), objects and arrays too. */
export function pathsOf(doc: unknown, prefix: JsonPath = []): JsonPath[] {
  const out: JsonPath[] = [];
  if (Array.isArray(doc)) {
    doc.forEach((v, i) => out.push([...prefix, i], ...pathsOf(v, [...prefix, i])));
  } else if (typeof doc === "object" && doc !== null) {
    for (const [k, v] of Object.entries(doc)) out.push([...prefix, k], ...pathsOf(v, [...prefix, k]));
  }
  return out;
}

export function getAt(doc: unknown, path: JsonPath): unknown {
  let v = doc;
  for (const key of path) v = (v as Record<string | number, unknown>)[key];
  return v;
}

type JsonKind = "null" | "boolean" | "number" | "string" | "array" | "object";
export function kindOf(v: unknown): JsonKind {
  if (v === null) return "null";
  if (Array.isArray(v)) return "array";
  return typeof v as JsonKind;
}

/** A value of each JSON kind, to put where another kind belongs. */
const SAMPLE_OF_KIND: Record<JsonKind, unknown> = {
  null: null,
  boolean: true,
  number: 7,
  string: "7",
  array: [7],
  object: { value: 7 },
};

/** What was done to the valid document, so a test can say which field the error must name. */
export type Mutation =
  | { kind: "wrongType"; path: JsonPath; value: unknown }
  | { kind: "replace"; path: JsonPath; value: unknown }
  | { kind: "delete"; path: JsonPath }
  | { kind: "extraKey"; path: JsonPath; key: string }
  | { kind: "wrap"; path: JsonPath };

export interface NearMiss {
  doc: unknown;
  mutation: Mutation;
}

function clone<T>(v: T): T {
  return structuredClone(v);
}

function setAt(doc: unknown, path: JsonPath, value: unknown): unknown {
  if (path.length === 0) return value;
  const copy = clone(doc);
  const parent = getAt(copy, path.slice(0, -1)) as Record<string | number, unknown>;
  // defineProperty, not `=`: a key like "__proto__" must become data, as JSON.parse would make it
  Object.defineProperty(parent, path[path.length - 1] as string | number, {
    value,
    enumerable: true,
    writable: true,
    configurable: true,
  });
  return copy;
}

function deleteAt(doc: unknown, path: JsonPath): unknown {
  const copy = clone(doc);
  const parent = getAt(copy, path.slice(0, -1));
  const key = path[path.length - 1] as string | number;
  if (Array.isArray(parent) && typeof key === "number") parent.splice(key, 1);
  else delete (parent as Record<string, unknown>)[key];
  return copy;
}

/** One mutation of `valid` at one of its paths (or at the root, for an extra key or a wrap). */
export function nearMiss(valid: unknown): fc.Arbitrary<NearMiss> {
  const paths = pathsOf(valid);
  const objects: JsonPath[] = [[], ...paths].filter((p) => kindOf(getAt(valid, p)) === "object");
  const anyPath = fc.constantFrom(...paths);
  const wrongType = anyPath.chain((path) => {
    const own = kindOf(getAt(valid, path));
    const others = (Object.keys(SAMPLE_OF_KIND) as JsonKind[]).filter((k) => k !== own);
    return fc.constantFrom(...others).map((k): NearMiss => ({
      doc: setAt(valid, path, SAMPLE_OF_KIND[k]),
      mutation: { kind: "wrongType", path, value: SAMPLE_OF_KIND[k] },
    }));
  });
  const replace = fc.tuple(anyPath, oddValue).map(([path, value]): NearMiss => ({
    doc: setAt(valid, path, value),
    mutation: { kind: "replace", path, value },
  }));
  const remove = anyPath.map((path): NearMiss => ({
    doc: deleteAt(valid, path),
    mutation: { kind: "delete", path },
  }));
  const extraKey = fc
    .tuple(
      fc.constantFrom(...objects),
      fc.oneof(
        fc.string({ minLength: 1, maxLength: 20 }),
        fc.constantFrom("__proto__", "constructor", "x".repeat(300)),
      ),
      oddValue,
    )
    .filter(([path, key]) => !Object.prototype.hasOwnProperty.call(getAt(valid, path), key))
    .map(([path, key, value]): NearMiss => ({
      doc: setAt(valid, [...path, key], value),
      mutation: { kind: "extraKey", path, key },
    }));
  const wrap = fc.constantFrom<JsonPath>([], ...paths).map((path): NearMiss => ({
    doc: setAt(valid, path, [getAt(valid, path)]),
    mutation: { kind: "wrap", path },
  }));
  return fc.oneof(wrongType, replace, remove, extraKey, wrap);
}

/** True when a prototype was polluted by a parsed payload (never: JSON.parse makes `__proto__` data). */
export function prototypePolluted(): boolean {
  return (
    (Object.prototype as Record<string, unknown>).polluted !== undefined ||
    (Array.prototype as unknown as Record<string, unknown>).polluted !== undefined
  );
}

/**
 * Whether a validation message names what the near miss broke: the field's path for a wrong type, a wrap
 * or a missing field (or, for a removed array item, the array; or a rule about the whole document), the
 * `path.key: is not a known field` line for an extra key, and for an odd value that field or another one
 * of the document (the value may break a rule that spans fields: an obstacle outside a smaller room).
 */
export function namesField(message: string, { mutation, doc }: NearMiss): boolean {
  const at = formatPath(mutation.path);
  switch (mutation.kind) {
    case "wrongType":
    case "wrap":
      return at === "" || message.includes(at);
    case "delete": {
      const parent = formatPath(mutation.path.slice(0, -1));
      return message.includes(at) || (parent !== "" && message.includes(parent)) || !/^\S+: /.test(message);
    }
    case "extraKey":
      return message.includes(`${formatPath([...mutation.path, mutation.key])}: is not a known field`);
    case "replace":
      return message.includes(at) || pathsOf(doc).some((p) => message.includes(`${formatPath(p)}:`));
  }
}

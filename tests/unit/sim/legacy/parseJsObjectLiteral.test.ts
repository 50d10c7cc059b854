import { describe, expect, it } from "vitest";
import { JsLiteralError, parseJsObjectLiteral } from "../../../../sim/legacy/parseJsObjectLiteral.js";

const good: Array<[string, string, unknown]> = [
  ["export default, unquoted keys", "export default { a: 1, b: { c: 2 } }", { a: 1, b: { c: 2 } }],
  ["const … export default", "const config = { a: 1 };\nexport default config;", { a: 1 }],
  ["let, var and no semicolons", "let c = { a: 1 }\nexport default c", { a: 1 }],
  ["var", "var c = {}; export default c", {}],
  ["quoted keys", `export default { "a b": 1, 'c': 2 }`, { "a b": 1, c: 2 }],
  [
    "both quotes, escapes",
    `export default { s: 'it\\'s', d: "say \\"hi\\"\\n\\u0041\\x42" }`,
    { s: "it's", d: 'say "hi"\nAB' },
  ],
  [
    "numbers",
    "export default { a: .5, b: -0.0008, c: 40, d: 1e3, e: -2.5E-1, f: +3, g: 5. }",
    { a: 0.5, b: -0.0008, c: 40, d: 1000, e: -0.25, f: 3, g: 5 },
  ],
  ["booleans", "export default { x: true, y: false }", { x: true, y: false }],
  [
    "arrays, nested and empty",
    "export default { a: [1, [2, 3], [], { b: [] }] }",
    { a: [1, [2, 3], [], { b: [] }] },
  ],
  ["trailing commas", "export default { a: [1, 2,], b: { c: 1, }, }", { a: [1, 2], b: { c: 1 } }],
  [
    "comments everywhere",
    "// head\n/* block\n over lines */ const config = { // a\n a: /* in */ 1, /* b */\n}; // tail\nexport default config // end",
    { a: 1 },
  ],
  ["CRLF line ends and a BOM", "\uFEFFexport default {\r\n  a: 1,\r\n}\r\n", { a: 1 }],
  ["identifiers with $ and _", "const $cfg_1 = { _a: 1, $b: 2 }; export default $cfg_1", { _a: 1, $b: 2 }],
  [
    "braces, quotes and words in strings and comments",
    `export default { a: "}", 'b': "export default x", /* } */ c: '{' }; // }`,
    { a: "}", b: "export default x", c: "{" },
  ],
  // What JSON5 (json5) reads that the hand-written reader before it refused; the scene schema refuses a
  // null or a non-finite number where a number belongs (tests/unit/sim/legacy/legacySceneFiles.test.ts).
  ["null", "export default { a: null }", { a: null }],
  ["hex numbers", "export default { a: 0x10 }", { a: 16 }],
  [
    "Infinity and NaN",
    "export default { a: Infinity, b: -Infinity, c: NaN }",
    { a: Infinity, b: -Infinity, c: NaN },
  ],
  ["a huge number", "export default { a: 1e999 }", { a: Infinity }],
  ["a repeated key: the last one, as in JavaScript", "export default { a: 1,\n a: 2 }", { a: 2 }],
  ["an unknown escape: the character, as in JavaScript", "export default { a: '\\q' }", { a: "q" }],
  ["a line continuation in a string", 'export default { a: "x\\\ny" }', { a: "xy" }],
];

const bad: Array<[string, string, number, number, string]> = [
  ["a bare object", "{ a: 1 }", 1, 1, 'expected "const config = {" or "export default {", found "{"'],
  [
    "an empty file",
    "  ",
    1,
    3,
    'expected "const config = {" or "export default {", found the end of the file',
  ],
  [
    "module.exports",
    "module.exports = { a: 1 }",
    1,
    1,
    'expected "const config = {" or "export default {", found "module"',
  ],
  ["a missing export", "const config = { a: 1 };\n", 2, 1, 'expected "export", found the end of the file'],
  [
    "exporting another name",
    "const config = {};\nexport default other;",
    2,
    16,
    'expected "config" after export default, found "other"',
  ],
  [
    "code after the export",
    "export default {};\nconsole.log(1)",
    2,
    1,
    'expected the end of the file, found "console"',
  ],
  ["a function call as a value", "export default {\n  a: foo(),\n}", 2, 6, 'unexpected "foo"'],
  ["an expression", "export default { a: 1 + 2 }", 1, 23, 'unexpected "+"'],
  ["a missing comma", "export default {\n  a: 1\n  b: 2\n}", 3, 3, 'unexpected "b"'],
  ["a missing colon", "export default { a 1 }", 1, 20, 'unexpected "1"'],
  ["a number key", "export default { 1: 1 }", 1, 18, 'unexpected "1"'],
  ["an array hole", "export default { a: [1,,2] }", 1, 24, 'unexpected ","'],
  ["an unclosed object", "export default { a: 1", 1, 22, "unexpected end of the file"],
  ["an unclosed nested object", "const c = { a: { b: 1 }\nexport default c", 2, 1, 'unexpected "export"'],
  ["an unterminated string", "export default {\n  a: 'abc\n}", 2, 10, "unterminated string"],
  ["a template literal", "export default { a: `x` }", 1, 21, 'unexpected "`"'],
  ["an unterminated comment", "export default { /* a: 1 }", 1, 18, "unterminated /* comment"],
  ["a leading zero", "export default { a: 012 }", 1, 21, 'unexpected "012"'],
  ["two dots", "export default { a: 1.2.3 }", 1, 21, 'unexpected "1.2.3"'],
  ["a double minus", "export default { a: --1 }", 1, 22, 'unexpected "-"'],
  ["minus true", "export default { a: -true }", 1, 22, 'unexpected "true"'],
  ["a blank after the sign", "export default { a: - 1 }", 1, 22, 'unexpected space after "-"'],
  ["a bad unicode escape", "export default { a: '\\u12' }", 1, 26, `unexpected "'"`],
  ["an array at the top", "export default [1]", 1, 16, 'expected an object literal "{", found "["'],
  ["a line break after CRLF lines", "export default {\r\n\r\n  a: ?,\r\n}", 3, 6, 'unexpected "?"'],
  ["a string after the export", 'export default {}; "x"', 1, 20, 'expected the end of the file, found """'],
];

describe("parseJsObjectLiteral", () => {
  it.each(good)("reads %s", (_what, text, value) => {
    expect(parseJsObjectLiteral(text)).toEqual(value);
  });

  it.each(bad)("refuses %s, naming the line and column", (_what, text, line, column, reason) => {
    const err = (() => {
      try {
        parseJsObjectLiteral(text);
      } catch (e) {
        return e;
      }
      return null;
    })();
    expect(err).toBeInstanceOf(JsLiteralError);
    expect(err).toMatchObject({ line, column, reason, message: `line ${line}, column ${column}: ${reason}` });
  });

  it("keeps a __proto__ key as plain data, never as the object's prototype", () => {
    const value = parseJsObjectLiteral('export default { "__proto__": { polluted: true } }');
    expect(Object.getPrototypeOf(value)).toBe(Object.prototype);
    expect(Object.keys(value)).toEqual(["__proto__"]);
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
  });

  it("reads deep nesting without a stack overflow (json5 parses without recursion)", () => {
    const deep = `export default { a: ${"[".repeat(100_000)}${"]".repeat(100_000)} }`;
    let depth = 0;
    for (let v = parseJsObjectLiteral(deep).a; Array.isArray(v); v = v[0] as unknown) depth++;
    expect(depth).toBe(100_000);
  });

  it("never evaluates the text", () => {
    const g = globalThis as Record<string, unknown>;
    expect(() => parseJsObjectLiteral("export default { a: (globalThis.hacked = 1) }")).toThrow(
      JsLiteralError,
    );
    expect(g.hacked).toBeUndefined();
  });
});

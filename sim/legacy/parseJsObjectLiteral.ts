import JSON5 from "json5";

/**
 * A safe reader for the text of a 2018 `sceneConfig.js` (spec/virtual-robot-2018.md §1.5). The file is an
 * ES module, but it is data: it is never evaluated (no eval, import or vm), so a scene file cannot run code.
 * Accepted, and nothing else:
 *
 *   const config = { … }; export default config      (also `let` / `var`; the semicolons are optional)
 *   export default { … }
 *
 * The object itself is read by json5 (JSON5 is the ES5 object-literal syntax the 2018 files are written
 * in: unquoted or quoted keys, single- or double-quoted strings, trailing commas, `//` and `/* *\/`
 * comments, `.5` and `+3`), so what a value may be is JSON5's: also `null`, hex numbers, `Infinity` and
 * `NaN` (the scene schema refuses a null or non-finite number where it expects a number), and a repeated
 * key keeps its last value, as JavaScript does. Every error names the line and column (1-based).
 */
export class JsLiteralError extends Error {
  constructor(
    readonly line: number,
    readonly column: number,
    readonly reason: string,
  ) {
    super(`line ${line}, column ${column}: ${reason}`);
    this.name = "JsLiteralError";
  }
}

const PREFIX = /^\s*(?:(?:const|let|var)\s+([A-Za-z_$][\w$]*)\s*=|export\s+default(?![\w$]))\s*/;
/** The word (or the one other character) at `at`: no sticky regex, whose lastIndex would be module state. */
const wordAt = (s: string, at: number) => /^(?:[A-Za-z_$][\w$]*|\S)/.exec(s.slice(at))?.[0] ?? null;
const wordOrNumberAt = (s: string, at: number) => /^(?:[\w$.]+|\S)/.exec(s.slice(at))?.[0] ?? null;

/** Parse a `sceneConfig.js` text and return the exported object. Throws JsLiteralError. */
export function parseJsObjectLiteral(text: string): Record<string, unknown> {
  const code = codeOnly(text);
  const prefix = PREFIX.exec(code);
  if (!prefix) {
    const at = code.search(/\S/);
    fail(
      text,
      at < 0 ? code.length : at,
      `expected "const config = {" or "export default {", found ${found(code, at)}`,
    );
  }
  const open = prefix[0].length;
  if (code[open] !== "{") fail(text, open, `expected an object literal "{", found ${found(code, open)}`);
  const close = matchingBrace(code, open);
  // The wrapper becomes blanks (line breaks kept), so json5's lines and columns are the file's own.
  const literal = blank(text.slice(0, open)) + text.slice(open, close < 0 ? text.length : close + 1);
  let value: unknown;
  try {
    value = JSON5.parse(literal);
  } catch (err) {
    throw fromJson5(text, err);
  }
  // json5 read the whole object, so a brace was missing only when it failed above; the check is for tsc.
  if (close < 0) fail(text, text.length, 'expected the object\'s closing "}", found the end of the file');
  checkSuffix(text, code, close + 1, prefix[1]);
  return value as Record<string, unknown>;
}

/** After the object: `;`, then `export default <name>` for the `const` form, then nothing but blanks. */
function checkSuffix(text: string, code: string, from: number, name: string | undefined): void {
  let at = from;
  const next = () => {
    at += /^\s*/.exec(code.slice(at))?.[0].length ?? 0;
    const word = wordAt(code, at);
    return { word, start: at, take: () => (at += word?.length ?? 0) };
  };
  const optionalSemicolon = () => {
    const t = next();
    if (t.word === ";") t.take();
  };
  const expect = (word: string, reason = `expected "${word}", found`) => {
    const t = next();
    if (t.word !== word) fail(text, t.start, `${reason} ${found(code, t.start)}`);
    t.take();
  };
  optionalSemicolon();
  if (name !== undefined) {
    expect("export");
    expect("default");
    expect(name, `expected "${name}" after export default, found`);
    optionalSemicolon();
  }
  const rest = next();
  if (rest.word !== null)
    fail(text, rest.start, `expected the end of the file, found ${found(code, rest.start)}`);
}

/**
 * The text with comments and the insides of strings turned into spaces (line breaks kept), the same length.
 * json5 reads one value, not a module: telling the wrapper's words and the object's braces from the same
 * characters in a comment or a string needs this much lexing, and no more (the values are json5's).
 */
function codeOnly(text: string): string {
  let out = "";
  for (let i = 0; i < text.length;) {
    const c = text[i] as string;
    const d = text[i + 1];
    let end: number;
    if (c === "/" && d === "/") end = lineEnd(text, i);
    else if (c === "/" && d === "*") {
      const stop = text.indexOf("*/", i + 2);
      if (stop < 0) fail(text, i, "unterminated /* comment");
      end = stop + 2;
    } else if (c === '"' || c === "'") {
      // the opening quote stays, so a string after the object is still seen there
      end = stringEnd(text, i);
      out += c;
      i++;
    } else {
      out += c;
      i++;
      continue;
    }
    out += blank(text.slice(i, end));
    i = end;
  }
  return out;
}

const LINE_BREAK = /[\n\r\u2028\u2029]/;

function lineEnd(text: string, from: number): number {
  let i = from;
  while (i < text.length && !LINE_BREAK.test(text[i] as string)) i++;
  return i;
}

/** Just past the string opened at text[from]; at the line break where an unterminated one stops. */
function stringEnd(text: string, from: number): number {
  const quote = text[from];
  for (let i = from + 1; i < text.length; i++) {
    const c = text[i] as string;
    if (c === quote) return i + 1;
    if (c === "\\") i++;
    else if (LINE_BREAK.test(c)) return i;
  }
  return text.length;
}

/** Where the object opened at `open` closes, in the comment- and string-free text; -1 when it never does. */
function matchingBrace(code: string, open: number): number {
  let depth = 0;
  for (let i = open; i < code.length; i++) {
    if (code[i] === "{") depth++;
    else if (code[i] === "}" && --depth === 0) return i;
  }
  return -1;
}

const blank = (s: string) => s.replace(/[^\n\r\u2028\u2029]/g, " ");

function found(code: string, at: number): string {
  if (at < 0 || at >= code.length) return "the end of the file";
  return `"${wordAt(code, at) ?? ""}"`;
}

/** The 1-based line and column of text[at] (CRLF is one line break, as in json5). */
function position(text: string, at: number): { line: number; column: number } {
  const before = text.slice(0, at);
  const lines = before.split(/\r\n|[\n\r\u2028\u2029]/);
  return { line: lines.length, column: (lines.at(-1)?.length ?? 0) + 1 };
}

function error(text: string, at: number, reason: string): JsLiteralError {
  const { line, column } = position(text, at);
  return new JsLiteralError(line, column, reason);
}

function fail(text: string, at: number, reason: string): never {
  throw error(text, at, reason);
}

/**
 * json5's SyntaxError ("JSON5: invalid character 'o' at 2:7") in this file's words: the whole word or
 * number it stopped in ("foo", "1.2.3"), at the column where that starts, and an unterminated string as one.
 */
function fromJson5(text: string, err: unknown): Error {
  const e = err as SyntaxError & { lineNumber?: number; columnNumber?: number };
  if (typeof e.lineNumber !== "number" || typeof e.columnNumber !== "number") return err as Error;
  // json5 counts lines at "\n" only and columns in UTF-16 units; a line break it stops at is column 0.
  const lineStart = text
    .split("\n")
    .slice(0, e.lineNumber - 1)
    .reduce((n, l) => n + l.length + 1, 0);
  let at = Math.min(lineStart + e.columnNumber - 1, text.length);
  if (at >= text.length || /^JSON5: invalid end of input/.test(e.message))
    return error(text, text.length, "unexpected end of the file");
  if (LINE_BREAK.test(text[at] as string)) return error(text, at, "unterminated string");
  // a sign must touch its number in JSON5 ("- 1" is refused)
  if (/\s/.test(text[at] as string)) return error(text, at, `unexpected space after "${text[at - 1] ?? ""}"`);
  while (at > 0 && /[\w$.]/.test(text[at] as string) && /[\w$.]/.test(text[at - 1] as string)) at--;
  return error(text, at, `unexpected "${wordOrNumberAt(text, at) ?? text[at]}"`);
}

/**
 * A small, safe reader for the text of a 2018 `sceneConfig.js` (spec/virtual-robot-2018.md §1.5). The file
 * is an ES module, but it is data: it is read here token by token and never evaluated (no eval, import or
 * vm), so a scene file cannot run code. Accepted, and nothing else:
 *
 *   const config = { … }; export default config      (also `let` / `var`; the semicolons are optional)
 *   export default { … }
 *
 * Values are object literals (unquoted or quoted keys, trailing commas), arrays, single- or double-quoted
 * strings, decimal numbers (`.5`, `-0.0008`, `1e3`), `true` and `false`; `//` and `/* *\/` comments go
 * anywhere whitespace does. Every error names the line and column (1-based) where it was found.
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

type Punct = "{" | "}" | "[" | "]" | ":" | "," | ";" | "=" | "-" | "+";
type Token =
  | { kind: "punct"; value: Punct; line: number; column: number }
  | { kind: "ident"; value: string; line: number; column: number }
  | { kind: "string"; value: string; line: number; column: number }
  | { kind: "number"; value: number; line: number; column: number }
  | { kind: "end"; line: number; column: number };

/** Deeper nesting than this is no scene; refusing it keeps the recursion far from the stack limit. */
const MAX_DEPTH = 64;
const PUNCT: ReadonlySet<string> = new Set<string>(["{", "}", "[", "]", ":", ",", ";", "=", "-", "+"]);
const IDENT_START = /[A-Za-z_$]/;
const IDENT_PART = /[A-Za-z0-9_$]/;
const DIGIT = /[0-9]/;
const ESCAPES: Record<string, string> = {
  n: "\n",
  t: "\t",
  r: "\r",
  b: "\b",
  f: "\f",
  v: "\v",
  "0": "\0",
  "\\": "\\",
  "'": "'",
  '"': '"',
  "/": "/",
};

/** Parse a `sceneConfig.js` text and return the exported object. Throws JsLiteralError. */
export function parseJsObjectLiteral(text: string): Record<string, unknown> {
  return new Reader(new Lexer(text)).module();
}

function describe(t: Token): string {
  switch (t.kind) {
    case "end":
      return "the end of the file";
    case "punct":
      return `"${t.value}"`;
    case "ident":
      return `"${t.value}"`;
    case "string":
      return "a string";
    case "number":
      return `the number ${t.value}`;
  }
}

class Reader {
  private ahead: Token | null = null;

  constructor(private readonly lexer: Lexer) {}

  module(): Record<string, unknown> {
    const first = this.peek();
    let value: Record<string, unknown>;
    if (first.kind === "ident" && ["const", "let", "var"].includes(first.value)) {
      this.next();
      const id = this.ident("a variable name");
      this.punct("=");
      value = this.objectAt(this.next(), 1);
      this.optional(";");
      this.keyword("export");
      this.keyword("default");
      const exported = this.next();
      if (exported.kind !== "ident" || exported.value !== id)
        fail(exported, `expected "${id}" after export default, found ${describe(exported)}`);
    } else if (first.kind === "ident" && first.value === "export") {
      this.next();
      this.keyword("default");
      value = this.objectAt(this.next(), 1);
    } else {
      fail(first, `expected "const config = {" or "export default {", found ${describe(first)}`);
    }
    this.optional(";");
    const rest = this.next();
    if (rest.kind !== "end") fail(rest, `expected the end of the file, found ${describe(rest)}`);
    return value;
  }

  private value(depth: number): unknown {
    const t = this.next();
    if (t.kind === "punct") {
      if (t.value === "{") return this.objectAt(t, depth + 1);
      if (t.value === "[") return this.arrayAt(t, depth + 1);
      if (t.value === "-" || t.value === "+") {
        const n = this.next();
        if (n.kind !== "number") fail(n, `expected a number after "${t.value}", found ${describe(n)}`);
        return t.value === "-" ? -n.value : n.value;
      }
    }
    if (t.kind === "string" || t.kind === "number") return t.value;
    if (t.kind === "ident" && t.value === "true") return true;
    if (t.kind === "ident" && t.value === "false") return false;
    return fail(t, `expected a value, found ${describe(t)}`);
  }

  private objectAt(open: Token, depth: number): Record<string, unknown> {
    if (open.kind !== "punct" || open.value !== "{")
      fail(open, `expected an object literal "{", found ${describe(open)}`);
    if (depth > MAX_DEPTH) fail(open, `nested deeper than ${MAX_DEPTH} levels`);
    const out: Record<string, unknown> = {};
    for (;;) {
      const key = this.next();
      if (key.kind === "punct" && key.value === "}") return out;
      if (key.kind !== "ident" && key.kind !== "string")
        fail(key, `expected a key or "}", found ${describe(key)}`);
      if (Object.hasOwn(out, key.value)) fail(key, `duplicate key "${key.value}"`);
      this.punct(":");
      // defineProperty, not assignment: a key "__proto__" stays a plain data property.
      Object.defineProperty(out, key.value, {
        value: this.value(depth),
        enumerable: true,
        writable: true,
        configurable: true,
      });
      const sep = this.next();
      if (sep.kind === "punct" && sep.value === "}") return out;
      if (sep.kind !== "punct" || sep.value !== ",")
        fail(sep, `expected "," or "}" after the value of "${key.value}", found ${describe(sep)}`);
    }
  }

  private arrayAt(open: Token, depth: number): unknown[] {
    if (depth > MAX_DEPTH) fail(open, `nested deeper than ${MAX_DEPTH} levels`);
    const out: unknown[] = [];
    for (;;) {
      const t = this.peek();
      if (t.kind === "punct" && t.value === "]") {
        this.next();
        return out;
      }
      out.push(this.value(depth));
      const sep = this.next();
      if (sep.kind === "punct" && sep.value === "]") return out;
      if (sep.kind !== "punct" || sep.value !== ",")
        fail(sep, `expected "," or "]" in an array, found ${describe(sep)}`);
    }
  }

  private ident(what: string): string {
    const t = this.next();
    if (t.kind !== "ident") fail(t, `expected ${what}, found ${describe(t)}`);
    return t.value;
  }

  private keyword(word: string): void {
    const t = this.next();
    if (t.kind !== "ident" || t.value !== word) fail(t, `expected "${word}", found ${describe(t)}`);
  }

  private punct(p: Punct): void {
    const t = this.next();
    if (t.kind !== "punct" || t.value !== p) fail(t, `expected "${p}", found ${describe(t)}`);
  }

  private optional(p: Punct): void {
    const t = this.peek();
    if (t.kind === "punct" && t.value === p) this.next();
  }

  private peek(): Token {
    this.ahead ??= this.lexer.next();
    return this.ahead;
  }

  private next(): Token {
    const t = this.peek();
    if (t.kind !== "end") this.ahead = null;
    return t;
  }
}

function fail(at: { line: number; column: number }, reason: string): never {
  throw new JsLiteralError(at.line, at.column, reason);
}

const isLineBreak = (c: string | undefined) => c === "\n" || c === "\r" || c === "\u2028" || c === "\u2029";
const isSpace = (c: string) =>
  c === " " || c === "\t" || c === "\v" || c === "\f" || c === "\uFEFF" || c === "\u00A0";

/** Reads the text one token at a time, on demand, so errors come in reading order. */
class Lexer {
  private i = 0;
  private line = 1;
  private lineStart = 0;

  constructor(private readonly text: string) {}

  /** The next token; `end` at the end of the text, and again on every later call. */
  next(): Token {
    this.skipBlanks();
    const { text } = this;
    const c = text[this.i];
    const at = this.here();
    if (c === undefined) return { kind: "end", ...at };
    if (PUNCT.has(c)) {
      this.i++;
      return { kind: "punct", value: c as Punct, ...at };
    }
    if (c === '"' || c === "'") return { kind: "string", value: this.string(c), ...at };
    if (DIGIT.test(c) || (c === "." && DIGIT.test(text[this.i + 1] ?? ""))) return this.number();
    if (IDENT_START.test(c)) {
      let j = this.i + 1;
      while (j < text.length && IDENT_PART.test(text[j] as string)) j++;
      const value = text.slice(this.i, j);
      this.i = j;
      return { kind: "ident", value, ...at };
    }
    return fail(at, `unexpected character ${JSON.stringify(c)}`);
  }

  private here(at = this.i): { line: number; column: number } {
    return { line: this.line, column: at - this.lineStart + 1 };
  }

  /** Step over one character, counting lines (CRLF is one line break). */
  private advance(): void {
    const c = this.text[this.i];
    if (isLineBreak(c) && !(c === "\r" && this.text[this.i + 1] === "\n")) {
      this.line++;
      this.lineStart = this.i + 1;
    }
    this.i++;
  }

  private skipBlanks(): void {
    const { text } = this;
    for (;;) {
      const c = text[this.i];
      if (c === undefined) return;
      if (isSpace(c) || isLineBreak(c)) this.advance();
      else if (c === "/" && text[this.i + 1] === "/") {
        while (this.i < text.length && !isLineBreak(text[this.i])) this.i++;
      } else if (c === "/" && text[this.i + 1] === "*") {
        const start = this.here();
        this.i += 2;
        while (!(text[this.i] === "*" && text[this.i + 1] === "/")) {
          if (this.i >= text.length) fail(start, "unterminated /* comment");
          this.advance();
        }
        this.i += 2;
      } else return;
    }
  }

  private string(quote: string): string {
    const start = this.here();
    let value = "";
    this.i++;
    for (;;) {
      const d = this.text[this.i];
      if (d === undefined || isLineBreak(d)) fail(start, "unterminated string");
      this.i++;
      if (d === quote) return value;
      if (d === "\\") {
        const { char, length } = escape(this.text, this.i - 1, this.here(this.i - 1));
        value += char;
        this.i += length - 1;
      } else {
        value += d;
      }
    }
  }

  private number(): Token {
    const { text } = this;
    const at = this.here();
    const m = /^(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?/.exec(
      text.slice(this.i, this.i + 400),
    ) as RegExpExecArray;
    const literal = m[0];
    const after = text[this.i + literal.length] ?? "";
    if (/^0\d/.test(literal)) fail(at, `"${literal}": a number must not start with 0`);
    if (IDENT_PART.test(after) || after === ".") fail(at, `"${literal}${after}…" is not a decimal number`);
    const value = Number(literal);
    if (!Number.isFinite(value)) fail(at, `"${literal}" is too large a number`);
    this.i += literal.length;
    return { kind: "number", value, ...at };
  }
}

/** The escape sequence at text[i] (a backslash): its character and how many source characters it took. */
function escape(
  text: string,
  i: number,
  at: { line: number; column: number },
): { char: string; length: number } {
  const e = text[i + 1] ?? "";
  const simple = ESCAPES[e];
  if (simple !== undefined && !(e === "0" && DIGIT.test(text[i + 2] ?? "")))
    return { char: simple, length: 2 };
  const hex = (n: number) => {
    const digits = text.slice(i + 2, i + 2 + n);
    if (!new RegExp(`^[0-9A-Fa-f]{${n}}$`).test(digits)) fail(at, `bad escape "\\${e}${digits}"`);
    return { char: String.fromCharCode(parseInt(digits, 16)), length: 2 + n };
  };
  if (e === "x") return hex(2);
  if (e === "u") return hex(4);
  return fail(at, `unsupported escape "\\${e}"`);
}

import { readdirSync, readFileSync } from "node:fs";
import { join, relative } from "node:path";
import ts from "typescript";
import { describe, expect, it } from "vitest";

/**
 * No module-level mutable state in the planner and the simulator (issue 14): they are pure, and a fleet
 * runs many sessions and worlds in one process, so anything a module keeps between calls is shared by all
 * of them (a reused search buffer, a cache) and makes one run depend on another. Reusable memory belongs to
 * an instance its owner holds (planner/SearchScratch.ts).
 *
 * What this catches, by reading each file's syntax tree (no type checker, so it stays fast and simple):
 * - a top-level `let` or `var`;
 * - a top-level `const` holding a container: `new X(…)` (a Map, Set, typed array, any class instance), an
 *   array literal, a /g or /y regular expression (its lastIndex moves), or an object literal with any of
 *   those inside (not inside functions); unless `as const` or a Readonly… / readonly T[] type annotation
 *   makes the compiler refuse every write through that name;
 * - anywhere in the file, a write through a top-level const: `NAME.x = …`, `NAME[i] += …`, `NAME.x++`,
 *   `delete NAME.x`, or a mutating method call (`NAME.push(…)`, `NAME.a.set(…)`, …);
 * - a class's `static` property that is not readonly, or a readonly one holding a container.
 * What it does not catch: a value returned by a call (a zod schema, `"0".charCodeAt(0)`) is trusted; a
 * write through an alias, a cast, or from another module; state hidden in a closure a top-level call made.
 */
const ROOTS = ["server/cleaner/planner", "sim"];

const MUTATORS = new Set([
  "push",
  "pop",
  "shift",
  "unshift",
  "splice",
  "sort",
  "reverse",
  "fill",
  "copyWithin",
  "set",
  "add",
  "delete",
  "clear",
]);

function readonlyType(type: ts.TypeNode | undefined): boolean {
  if (type === undefined) return false;
  if (ts.isTypeOperatorNode(type)) return type.operator === ts.SyntaxKind.ReadonlyKeyword;
  return ts.isTypeReferenceNode(type) && type.typeName.getText().startsWith("Readonly");
}

/** Why `expr` is a mutable container, or null. Functions are not looked into (their state is per call). */
function mutableValue(expr: ts.Expression): string | null {
  if (ts.isParenthesizedExpression(expr) || ts.isSatisfiesExpression(expr))
    return mutableValue(expr.expression);
  if (ts.isAsExpression(expr))
    return ts.isTypeReferenceNode(expr.type) && expr.type.typeName.getText() === "const"
      ? null
      : mutableValue(expr.expression);
  if (ts.isNewExpression(expr)) return `new ${expr.expression.getText()}`;
  if (ts.isArrayLiteralExpression(expr)) return "an array literal";
  if (ts.isRegularExpressionLiteral(expr))
    return /\/[a-z]*[gy][a-z]*$/.test(expr.text) ? "a /g or /y regex" : null;
  if (ts.isObjectLiteralExpression(expr))
    for (const p of expr.properties) {
      const inner = ts.isPropertyAssignment(p) ? mutableValue(p.initializer) : null;
      if (inner !== null) return `an object holding ${inner}`;
    }
  return null;
}

/** The identifier a property/element access chain starts from (`a` of `a.b[c].d`), or null. */
function rootName(expr: ts.Expression): string | null {
  let e: ts.Expression = expr;
  while (
    ts.isPropertyAccessExpression(e) ||
    ts.isElementAccessExpression(e) ||
    ts.isParenthesizedExpression(e) ||
    ts.isAsExpression(e) ||
    ts.isNonNullExpression(e)
  )
    e = e.expression;
  return ts.isIdentifier(e) && e !== expr ? e.text : null;
}

function isAssignment(kind: ts.SyntaxKind): boolean {
  return kind >= ts.SyntaxKind.FirstAssignment && kind <= ts.SyntaxKind.LastAssignment;
}

/** Every module-level mutable state in one source text, as "line: what". */
function moduleStateIn(fileName: string, text: string): string[] {
  const file = ts.createSourceFile(fileName, text, ts.ScriptTarget.Latest, true, ts.ScriptKind.TS);
  const found: string[] = [];
  const report = (node: ts.Node, what: string): void => {
    const { line } = file.getLineAndCharacterOfPosition(node.getStart(file));
    found.push(`${line + 1}: ${what}`);
  };
  const consts = new Set<string>();
  for (const statement of file.statements) {
    if (ts.isVariableStatement(statement)) {
      const isConst = (statement.declarationList.flags & ts.NodeFlags.Const) !== 0;
      for (const d of statement.declarationList.declarations) {
        const name = d.name.getText(file);
        if (!isConst) {
          report(d, `top-level let/var ${name}`);
          continue;
        }
        consts.add(name);
        const why = d.initializer && !readonlyType(d.type) ? mutableValue(d.initializer) : null;
        if (why !== null) report(d, `top-level const ${name} is ${why}`);
      }
    }
    if (ts.isClassDeclaration(statement))
      for (const m of statement.members) {
        if (!ts.isPropertyDeclaration(m)) continue;
        const mods = ts.getModifiers(m) ?? [];
        if (!mods.some((x) => x.kind === ts.SyntaxKind.StaticKeyword)) continue;
        const name = `${statement.name?.text ?? "class"}.${m.name.getText(file)}`;
        if (!mods.some((x) => x.kind === ts.SyntaxKind.ReadonlyKeyword))
          report(m, `static ${name} is not readonly`);
        else {
          const why = m.initializer && !readonlyType(m.type) ? mutableValue(m.initializer) : null;
          if (why !== null) report(m, `static ${name} is ${why}`);
        }
      }
  }
  const visit = (node: ts.Node): void => {
    let target: ts.Expression | null = null;
    if (ts.isBinaryExpression(node) && isAssignment(node.operatorToken.kind)) target = node.left;
    else if (
      (ts.isPrefixUnaryExpression(node) || ts.isPostfixUnaryExpression(node)) &&
      (node.operator === ts.SyntaxKind.PlusPlusToken || node.operator === ts.SyntaxKind.MinusMinusToken)
    )
      target = node.operand;
    else if (ts.isDeleteExpression(node)) target = node.expression;
    else if (
      ts.isCallExpression(node) &&
      ts.isPropertyAccessExpression(node.expression) &&
      MUTATORS.has(node.expression.name.text)
    )
      target = node.expression;
    const root = target && rootName(target);
    if (root !== null && root !== undefined && consts.has(root))
      report(node, `writes through top-level const ${root}: ${node.getText(file).slice(0, 60)}`);
    ts.forEachChild(node, visit);
  };
  visit(file);
  return found;
}

function sourcesUnder(dir: string): string[] {
  return readdirSync(dir, { withFileTypes: true }).flatMap((e) => {
    const path = join(dir, e.name);
    if (e.isDirectory()) return sourcesUnder(path);
    return e.name.endsWith(".ts") && !e.name.endsWith(".d.ts") ? [path] : [];
  });
}

describe("module-level mutable state (planner/ and sim/ are pure)", () => {
  const root = process.cwd();
  const files = ROOTS.flatMap((r) => sourcesUnder(join(root, r)));

  it("finds the planner's and the simulator's sources", () => {
    expect(files.length).toBeGreaterThan(30);
  });

  it.each(files.map((f) => [relative(root, f), f]))("%s keeps no state at module level", (_name, path) => {
    expect(moduleStateIn(path, readFileSync(path, "utf8"))).toEqual([]);
  });

  it("flags each kind it claims to catch", () => {
    const flagged = (src: string): number => moduleStateIn("x.ts", src).length;
    expect(flagged("let n = 0;")).toBe(1);
    expect(flagged("var n = 0;")).toBe(1);
    expect(flagged("const heap = new BinaryHeap();")).toBe(1);
    expect(flagged("const buf = new Int32Array(8);")).toBe(1);
    expect(flagged("const cache = new Map<string, number>();")).toBe(1);
    expect(flagged("const order = [0, 1, 2];")).toBe(1);
    expect(flagged("const words = /\\w+/g;")).toBe(1);
    expect(flagged("export const s = { name: 'seed', rechecks: new RecheckPolicy(1, 0) };")).toBe(1);
    expect(flagged("const box = { n: 0 };\nexport function f() { box.n++; }")).toBe(1);
    expect(flagged("const box = { n: 0 };\nexport function f() { box.n = 2; }")).toBe(1);
    expect(flagged("const t: Record<string, number> = {};\nexport function f() { t['a'] += 1; }")).toBe(1);
    expect(flagged("const t = { m: {} as Record<string, number> };\nfunction f() { delete t.m.a; }")).toBe(1);
    expect(flagged("const DC: readonly number[] = [0, 1];\nfunction f() { (DC as number[]).push(2); }")).toBe(
      1,
    );
    expect(flagged("class S { private static shared: S | null = null; }")).toBe(1);
    expect(flagged("class S { static readonly cache = new Map(); }")).toBe(1);
  });

  it("accepts what the compiler keeps read-only, and state owned by instances or calls", () => {
    const flagged = (src: string): string[] => moduleStateIn("x.ts", src);
    expect(flagged("const DC = [0, 1, 0, -1] as const;")).toEqual([]);
    expect(flagged("const MOVES: readonly string[] = ['w', 'a'];")).toEqual([]);
    expect(flagged("const PUNCT: ReadonlySet<string> = new Set(['{']);")).toEqual([]);
    expect(flagged("const ZERO = '0'.charCodeAt(0);\nconst RE = /^[01]*$/;")).toEqual([]);
    expect(
      flagged("export function f() { const a = [1]; a.push(2); let n = 0; n++; return new Map(); }"),
    ).toEqual([]);
    expect(
      flagged("class C { private readonly heap = new BinaryHeap(); static of() { return new C(); } }"),
    ).toEqual([]);
  });
});

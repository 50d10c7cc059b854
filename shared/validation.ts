import type { z } from "zod";

/** `["staticObstacles", 2, "w"]` → `staticObstacles[2].w` */
export function formatPath(path: readonly PropertyKey[]): string {
  let out = "";
  for (const key of path) {
    if (typeof key === "number") out += `[${key}]`;
    else out += out === "" ? String(key) : `.${String(key)}`;
  }
  return out;
}

/** zod's default wording for a missing or mistyped field is technical; say it the way a person would. */
function reasonOf(issue: z.core.$ZodIssue): string {
  if (issue.code !== "invalid_type") return issue.message;
  const m = /^Invalid input: expected (\w+), received (\w+)$/.exec(issue.message);
  if (!m) return issue.message;
  return m[2] === "undefined"
    ? "is required"
    : `must be ${/^[aeiou]/.test(m[1] ?? "") ? "an" : "a"} ${m[1]} (got ${m[2]})`;
}

/**
 * One line per problem, each naming the field and the reason: `room.cols: must be an integer`,
 * `robot: is required`, `staticObstacles[0].colour: is not a known field`.
 */
export function describeZodError(error: z.ZodError): string {
  return error.issues
    .flatMap((issue) => {
      if (issue.code === "unrecognized_keys")
        return issue.keys.map((key) => `${formatPath([...issue.path, key])}: is not a known field`);
      const where = formatPath(issue.path);
      return [where === "" ? reasonOf(issue) : `${where}: ${reasonOf(issue)}`];
    })
    .join("; ");
}

export type Parsed<T> = { ok: true; value: T } | { ok: false; error: string };

/** Validate untrusted data against a schema; never throws. */
export function parseWith<T>(schema: z.ZodType<T>, data: unknown): Parsed<T> {
  const result = schema.safeParse(data);
  return result.success
    ? { ok: true, value: result.data }
    : { ok: false, error: describeZodError(result.error) };
}

/** Parse a JSON text then validate it; a syntax error is reported like a schema error. */
export function parseJsonWith<T>(schema: z.ZodType<T>, text: string): Parsed<T> {
  let data: unknown;
  try {
    data = JSON.parse(text);
  } catch (err) {
    return { ok: false, error: `not valid JSON (${(err as Error).message})` };
  }
  return parseWith(schema, data);
}

import { createHash } from "node:crypto";

/**
 * /api/docs: the OpenAPI document as a plain page, rendered on the server (no script, so the console's CSP
 * stays strict). Its one inline stylesheet is allowed by hash.
 */
const STYLE = `body{font-family:system-ui,sans-serif;margin:1rem auto;max-width:60rem;padding:0 1rem;line-height:1.4}
h2{margin-top:2rem;border-bottom:1px solid #ccc}section{margin:1rem 0;padding:.5rem 1rem;border:1px solid #ddd;border-radius:8px}
code,pre{font-family:ui-monospace,monospace;font-size:.85rem}pre{background:#f4f4f6;padding:.5rem;overflow:auto;max-height:20rem}
.m{display:inline-block;min-width:4.5rem;font-weight:bold;text-transform:uppercase}.a{color:#555;font-size:.9rem}
@media (prefers-color-scheme:dark){body{background:#12151c;color:#e9ecf2}pre{background:#1d2330}section{border-color:#333}}`;

export const DOCS_STYLE_HASH = `sha256-${createHash("sha256").update(STYLE).digest("base64")}`;

const esc = (s: string) =>
  s.replace(
    /[&<>"']/g,
    (c) => ({ "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;", "'": "&#39;" })[c] ?? c,
  );

interface Operation {
  summary?: string;
  description?: string;
  tags?: string[];
  security?: unknown[];
  "x-ddr-role"?: string;
  requestBody?: { content: Record<string, { schema: unknown }> };
  parameters?: Array<{ name: string; in: string; description?: string; required?: boolean }>;
  responses: Record<string, { description: string; content?: Record<string, { schema: unknown }> }>;
}

export function renderDocsPage(doc: Record<string, unknown>): string {
  const info = doc.info as { title: string; version: string; description: string };
  const paths = doc.paths as Record<string, Record<string, Operation>>;
  const byTag = new Map<string, string[]>();
  for (const [path, ops] of Object.entries(paths))
    for (const [method, op] of Object.entries(ops)) {
      const access = op["x-ddr-role"]
        ? "admins only"
        : op.security?.length
          ? "logged-in users"
          : "open to anybody";
      const params = (op.parameters ?? [])
        .map((p) => `<li><code>${esc(p.name)}</code> (${esc(p.in)}) ${esc(p.description ?? "")}</li>`)
        .join("");
      const body = op.requestBody?.content["application/json"]?.schema;
      const responses = Object.entries(op.responses)
        .map(([status, r]) => {
          const schema = r.content ? Object.values(r.content)[0]?.schema : undefined;
          const shown =
            schema && !(schema as { $ref?: string }).$ref
              ? `<details><summary>body</summary><pre>${esc(JSON.stringify(schema, null, 2))}</pre></details>`
              : "";
          return `<li><b>${esc(status)}</b> ${esc(r.description)}${shown}</li>`;
        })
        .join("");
      const html = `<section><h3><span class="m">${esc(method)}</span> <code>${esc(path)}</code></h3>
<p>${esc(op.summary ?? "")}</p>${op.description ? `<p>${esc(op.description)}</p>` : ""}
<p class="a">${access}</p>${params ? `<p>Parameters</p><ul>${params}</ul>` : ""}
${body ? `<p>Body</p><pre>${esc(JSON.stringify(body, null, 2))}</pre>` : ""}<p>Answers</p><ul>${responses}</ul></section>`;
      const tag = op.tags?.[0] ?? "other";
      byTag.set(tag, [...(byTag.get(tag) ?? []), html]);
    }
  const sections = [...byTag]
    .map(([tag, ops]) => `<h2 id="${esc(tag)}">${esc(tag)}</h2>${ops.join("\n")}`)
    .join("\n");
  return `<!doctype html><html lang="en"><head><meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1"><link rel="icon" href="data:,"><title>${esc(info.title)}</title>
<style>${STYLE}</style></head><body><h1>${esc(info.title)} <small>${esc(info.version)}</small></h1>
<p>${esc(info.description)}</p><p>The machine-readable document: <a href="/api/openapi.json">/api/openapi.json</a>
(OpenAPI 3.1). <a href="/">Back to the console</a>.</p>${sections}</body></html>`;
}

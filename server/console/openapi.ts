import { z } from "zod";
import { ErrorBodySchema } from "../../shared/api.js";
import type { RouteSpec } from "./ApiRegistry.js";

const STATE_CHANGING = new Set(["post", "put", "patch", "delete"]);

/** A JSON Schema (draft 2020-12, the dialect of OpenAPI 3.1) of a zod schema, without its `$schema`. */
function jsonSchema(schema: z.ZodType, io: "input" | "output"): Record<string, unknown> {
  const { $schema: _dialect, ...rest } = z.toJSONSchema(schema, { io, unrepresentable: "any" });
  return rest;
}

const errorBody = (description: string) => ({
  description,
  content: { "application/json": { schema: { $ref: "#/components/schemas/Error" } } },
});

/** `/robots/:id/start` → `/robots/{id}/start` */
export function openApiPath(expressPath: string): string {
  return expressPath.replace(/:([A-Za-z_]\w*)/g, "{$1}");
}

function operation(spec: RouteSpec): Record<string, unknown> {
  const parameters: unknown[] = [];
  for (const [name, p] of Object.entries(spec.params ?? {}))
    parameters.push({
      name,
      in: "path",
      required: true,
      description: p.description,
      schema: { type: "string", pattern: p.pattern },
    });
  for (const [name, field] of Object.entries(spec.query?.shape ?? {})) {
    const schema = field as z.ZodType;
    parameters.push({
      name,
      in: "query",
      required: !schema.safeParse(undefined).success,
      ...(schema.description ? { description: schema.description } : {}),
      schema: jsonSchema(schema, "input"),
    });
  }
  const responses: Record<string, unknown> = {};
  for (const [status, r] of Object.entries(spec.responses)) {
    const type = r.contentType ?? "application/json";
    responses[status] = {
      description: r.description,
      ...(r.schema ? { content: { [type]: { schema: jsonSchema(r.schema, "output") } } } : {}),
      ...(!r.schema && r.contentType ? { content: { [type]: { schema: { type: "string" } } } } : {}),
    };
  }
  const changes = STATE_CHANGING.has(spec.method);
  if (spec.body || spec.query || spec.params) responses["400"] ??= errorBody("the request is not valid");
  if (spec.access !== "public") {
    responses["401"] ??= errorBody("not logged in");
    if (changes) responses["403"] ??= errorBody("missing or wrong CSRF token, or another origin");
  }
  if (spec.access === "admin") responses["403"] = errorBody("needs the admin role (or a CSRF problem)");
  responses["500"] ??= errorBody("internal error (no details are given)");
  const security = spec.access === "public" ? [] : changes ? [{ session: [], csrf: [] }] : [{ session: [] }];
  return {
    operationId: `${spec.method}${openApiPath(spec.path)
      .replace(/[{}]/g, "")
      .split(/[/-]/)
      .map((w) => (w ? w[0]?.toUpperCase() + w.slice(1) : ""))
      .join("")}`,
    summary: spec.summary,
    ...(spec.description ? { description: spec.description } : {}),
    tags: [spec.tag],
    security,
    ...(parameters.length ? { parameters } : {}),
    ...(spec.body
      ? {
          requestBody: {
            required: true,
            content: { "application/json": { schema: jsonSchema(spec.body, "input") } },
          },
        }
      : {}),
    responses,
    ...(spec.access === "admin" ? { "x-ddr-role": "admin" } : {}),
  };
}

/** The OpenAPI 3.1 document of the console's REST API, built from the registered routes. */
export function buildOpenApi(routes: readonly RouteSpec[], version: string): Record<string, unknown> {
  const paths: Record<string, Record<string, unknown>> = {};
  for (const spec of routes) {
    const p = `/api${openApiPath(spec.path)}`;
    paths[p] ??= {};
    paths[p][spec.method] = operation(spec);
  }
  const tags = [...new Set(routes.map((r) => r.tag))].map((name) => ({ name }));
  return {
    openapi: "3.1.0",
    info: {
      title: "DDR Cleaner console API",
      version,
      description:
        "The console's REST API. Log in with POST /api/login; the answer sets the session cookie and gives " +
        "the CSRF token every state-changing request must send in X-CSRF-Token. START and STOP are the only " +
        "commands; no route moves the robot. Live state comes over MQTT on WebSocket /mqtt (read-only).",
    },
    servers: [{ url: "/" }],
    tags,
    paths,
    components: {
      schemas: { Error: jsonSchema(ErrorBodySchema, "output") },
      securitySchemes: {
        session: { type: "apiKey", in: "cookie", name: "ddr.sid", description: "set by POST /api/login" },
        csrf: {
          type: "apiKey",
          in: "header",
          name: "X-CSRF-Token",
          description: "the csrfToken of POST /api/login or GET /api/session",
        },
      },
    },
  };
}

import type { Request, RequestHandler, Response, Router } from "express";
import type { z } from "zod";

/** Who may call a route: anybody, any logged-in user, or admins only. */
export type Access = "public" | "user" | "admin";

export interface ResponseSpec {
  description: string;
  /** the JSON body; absent for answers without one */
  schema?: z.ZodType;
  /** default application/json */
  contentType?: string;
}

/** One REST route, as it is registered and as the OpenAPI document describes it. */
export interface RouteSpec {
  method: "get" | "post" | "put" | "patch" | "delete";
  /** Express syntax under /api: `/robots/:id/start` */
  path: string;
  summary: string;
  description?: string;
  tag: string;
  access: Access;
  body?: z.ZodType;
  query?: z.ZodObject;
  /** path parameters: name → what it is and the pattern it must match */
  params?: Record<string, { description: string; pattern: string }>;
  responses: Record<number, ResponseSpec>;
}

export type RouteHandler = (req: Request, res: Response) => void | Promise<void>;

/**
 * Every /api route is registered here, with its guards (by `access`) and its description; the OpenAPI
 * document is built from the same list, so it cannot leave a route out.
 */
export class ApiRegistry {
  readonly routes: RouteSpec[] = [];

  constructor(
    private readonly router: Router,
    private readonly guards: Record<Access, RequestHandler[]>,
  ) {}

  /** `before` runs ahead of the handler, after the access guards (the login route's rate limiters). */
  route(spec: RouteSpec, handler: RouteHandler, before: RequestHandler[] = []): void {
    this.routes.push(spec);
    // Express 5 passes a rejected promise to the error middleware by itself.
    this.router[spec.method](spec.path, ...this.guards[spec.access], ...before, handler);
  }
}

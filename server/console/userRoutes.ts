import { z } from "zod";
import {
  NewUserBodySchema,
  USER_NAME_RE,
  UserRecordSchema,
  UserUpdateBodySchema,
  type PublicUser,
  type UserRecord,
} from "../../shared/api.js";
import type { Logger } from "../../shared/logger.js";
import type { ApiRegistry } from "./ApiRegistry.js";
import { HttpError, parseBody } from "./errors.js";
import { UserError, type UserStore } from "./UserStore.js";

export interface UserRoutesDeps {
  users: UserStore;
  /** end every session of a user but `except` (and close their MQTT connections) */
  endSessionsOf: (name: string, except?: string) => void;
  logger: Logger;
}

const nameParam = { name: { description: "the user's name", pattern: USER_NAME_RE.source } };
const error = z.object({ error: z.string() });

function userName(raw: unknown): string {
  const name = typeof raw === "string" ? raw : "";
  if (!USER_NAME_RE.test(name)) throw new HttpError(400, `name must match ${USER_NAME_RE.source}`);
  return name;
}

/** A UserError as an HTTP answer: unknown → 404, the rest (exists, the last admin) → 409. */
async function asHttp<T>(work: () => T | Promise<T>): Promise<T> {
  try {
    return await work();
  } catch (err) {
    if (err instanceof UserError)
      throw new HttpError(err.kind === "unknown" ? 404 : err.kind === "invalid" ? 400 : 409, err.message);
    throw err;
  }
}

/** GET/POST /api/users, PATCH/DELETE /api/users/{name}: the console's accounts (admins only). */
export function userRoutes(api: ApiRegistry, deps: UserRoutesDeps): void {
  const { users } = deps;
  const record = (name: string): UserRecord => {
    const found = users.list().find((u) => u.name.toLowerCase() === name.toLowerCase());
    if (!found) throw new HttpError(404, `no user ${name}`);
    return found;
  };

  api.route(
    {
      method: "get",
      path: "/users",
      tag: "users",
      summary: "The console's users and their roles",
      access: "admin",
      responses: { 200: { description: "the users", schema: z.array(UserRecordSchema) } },
    },
    (_req, res) => {
      res.json(users.list());
    },
  );

  api.route(
    {
      method: "post",
      path: "/users",
      tag: "users",
      summary: "Add a user (admin: settings, users, simulated devices; operator: START/STOP, watch)",
      access: "admin",
      body: NewUserBodySchema,
      responses: {
        201: { description: "created", schema: UserRecordSchema },
        409: { description: "the name is taken", schema: error },
      },
    },
    async (req, res) => {
      const body = parseBody(NewUserBodySchema, req.body);
      await asHttp(() => users.add(body.name, body.password, body.role));
      deps.logger.info({ by: (req.user as PublicUser).name, user: body.name, role: body.role }, "user added");
      res.status(201).json(record(body.name));
    },
  );

  api.route(
    {
      method: "patch",
      path: "/users/:name",
      tag: "users",
      summary: "Change a user's role or password; a new password ends the user's other sessions",
      access: "admin",
      params: nameParam,
      body: UserUpdateBodySchema,
      responses: {
        200: { description: "changed", schema: UserRecordSchema },
        404: { description: "no such user", schema: error },
        409: { description: "it would leave no admin", schema: error },
      },
    },
    async (req, res) => {
      const name = userName(req.params.name);
      const body = parseBody(UserUpdateBodySchema, req.body);
      const me = req.user as PublicUser;
      await asHttp(async () => {
        if (body.role) users.setRole(name, body.role);
        if (body.password) {
          await users.setPassword(name, body.password);
          deps.endSessionsOf(name, req.sessionID);
        }
      });
      deps.logger.info({ by: me.name, user: name, role: body.role ?? null }, "user changed");
      res.json(record(name));
    },
  );

  api.route(
    {
      method: "delete",
      path: "/users/:name",
      tag: "users",
      summary: "Remove a user; their sessions and MQTT connections end",
      access: "admin",
      params: nameParam,
      responses: {
        200: { description: "removed", schema: z.object({ ok: z.literal(true) }) },
        404: { description: "no such user", schema: error },
        409: { description: "the last admin, or yourself", schema: error },
      },
    },
    async (req, res) => {
      const name = userName(req.params.name);
      const me = req.user as PublicUser;
      if (name.toLowerCase() === me.name.toLowerCase())
        throw new HttpError(409, "you cannot remove yourself; log in as another admin");
      await asHttp(() => users.remove(name));
      deps.endSessionsOf(name);
      deps.logger.info({ by: me.name, user: name }, "user removed");
      res.json({ ok: true });
    },
  );
}

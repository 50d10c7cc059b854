import { z } from "zod";
import type { PublicUser } from "../../shared/api.js";
import { robotIdSchema } from "../../shared/messages.js";
import { RuntimeSettingsSchema } from "../../shared/settings.js";
import type { ApiRegistry } from "./ApiRegistry.js";
import { parseBody, parseQuery } from "./errors.js";
import type { SettingsStore } from "./SettingsStore.js";

const RobotQuerySchema = z
  .object({ robot: robotIdSchema.optional().describe("the robot (default: this system's robot)") })
  .strict();

/** GET and PUT /api/settings: the runtime settings of one robot (admins only). */
export function settingsRoutes(api: ApiRegistry, deps: { settings: SettingsStore; robotId: string }): void {
  api.route(
    {
      method: "get",
      path: "/settings",
      tag: "settings",
      summary: "The runtime settings: temperature limit, time window, start distance, timeouts, strategy",
      access: "admin",
      query: RobotQuerySchema,
      responses: { 200: { description: "the settings in force", schema: RuntimeSettingsSchema } },
    },
    (req, res) => {
      const { robot } = parseQuery(RobotQuerySchema, req.query);
      res.json(deps.settings.get(robot ?? deps.robotId));
    },
  );

  api.route(
    {
      method: "put",
      path: "/settings",
      tag: "settings",
      summary: "Change the runtime settings; the cleaner applies them from its next START",
      description: "Published retained on ddr/{robot}/settings; kept across restarts.",
      access: "admin",
      query: RobotQuerySchema,
      body: RuntimeSettingsSchema,
      responses: { 200: { description: "stored and published", schema: RuntimeSettingsSchema } },
    },
    async (req, res) => {
      const { robot } = parseQuery(RobotQuerySchema, req.query);
      const settings = parseBody(RuntimeSettingsSchema, req.body);
      await deps.settings.set(robot ?? deps.robotId, settings, (req.user as PublicUser).name);
      res.json(settings);
    },
  );
}

import { ClockBodySchema, ThermometerBodySchema } from "../../shared/api.js";
import type { HueLinkButton } from "../../shared/messages.js";
import { topics } from "../../shared/topics.js";
import type { MqttBus } from "../mqtt/MqttBus.js";
import type { ApiRegistry } from "./ApiRegistry.js";
import { HttpError, parseBody } from "./errors.js";
import type { RobotDirectory } from "./RobotDirectory.js";

export interface DeviceRoutesDeps {
  bus: Pick<MqttBus, "publish">;
  directory: RobotDirectory;
  confirmTimeoutMs: number;
}

/**
 * PUT /api/devices/thermometer and /clock: set the simulated devices (admins); POST
 * /api/devices/hue/linkbutton presses the mock Hue bridge's link button. The answer comes once the
 * device has published a reading with the new value, so a START sent afterwards is judged on it.
 */
export function deviceRoutes(api: ApiRegistry, deps: DeviceRoutesDeps): void {
  api.route(
    {
      method: "put",
      path: "/devices/thermometer",
      tag: "simulated devices",
      summary: "Set the virtual thermometer; answers once it has published the value",
      access: "admin",
      body: ThermometerBodySchema,
      responses: {
        200: { description: "the thermometer reads the value now", schema: ThermometerBodySchema },
        504: { description: "the thermometer did not confirm" },
      },
    },
    async (req, res) => {
      const { value } = parseBody(ThermometerBodySchema, req.body);
      const seen = deps.directory.awaitReading("thermometer", (v) => v === value, deps.confirmTimeoutMs);
      await deps.bus.publish(topics.deviceSet("thermometer"), { value });
      if (!(await seen)) throw new HttpError(504, "the thermometer did not confirm the new value");
      res.json({ value });
    },
  );

  api.route(
    {
      method: "put",
      path: "/devices/clock",
      tag: "simulated devices",
      summary: "Set the virtual clock (it runs on from there); answers once it has published the time",
      access: "admin",
      body: ClockBodySchema,
      responses: {
        200: { description: "the clock reads the time now", schema: ClockBodySchema },
        504: { description: "the clock did not confirm" },
      },
    },
    async (req, res) => {
      const { time } = parseBody(ClockBodySchema, req.body);
      const full = time.length === 5 ? `${time}:00` : time;
      // The clock runs on, so accept any reading within the minute that was set.
      const seen = deps.directory.awaitReading(
        "clock",
        (v) => typeof v === "string" && v.slice(0, 5) === full.slice(0, 5),
        deps.confirmTimeoutMs,
      );
      await deps.bus.publish(topics.deviceSet("clock"), { time: full });
      if (!(await seen)) throw new HttpError(504, "the clock did not confirm the new time");
      res.json({ time: full });
    },
  );

  api.route(
    {
      method: "post",
      path: "/devices/hue/linkbutton",
      tag: "simulated devices",
      summary: "Press the link button of the embedded mock Hue bridge (pairing: npm run hue:pair)",
      access: "admin",
      responses: { 202: { description: "the press was sent; the bridge accepts pairings for 30 s" } },
    },
    async (_req, res) => {
      const press: HueLinkButton = { press: true };
      await deps.bus.publish(topics.hueMockLinkButton(), press);
      res.status(202).json({ pressed: true });
    },
  );
}

import { ClockBodySchema, ThermometerBodySchema } from "../../shared/api.js";
import type { HueLinkButton } from "../../shared/messages.js";
import type { TopicInput } from "../../shared/topicTable.js";
import { topics } from "../../shared/topics.js";
import type { z } from "zod";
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
  deviceSetRoute(api, deps, {
    device: "thermometer",
    summary: "Set the virtual thermometer; answers once it has published the value",
    body: ThermometerBodySchema,
    confirmed: "the thermometer reads the value now",
    what: "value",
    set: ({ value }) => ({ payload: { value }, accepts: (v) => v === value }),
  });

  deviceSetRoute(api, deps, {
    device: "clock",
    summary: "Set the virtual clock (it runs on from there); answers once it has published the time",
    body: ClockBodySchema,
    confirmed: "the clock reads the time now",
    what: "time",
    set: ({ time }) => {
      const full = time.length === 5 ? `${time}:00` : time;
      // The clock runs on, so accept any reading within the minute that was set.
      const accepts = (v: unknown) => typeof v === "string" && v.slice(0, 5) === full.slice(0, 5);
      return { payload: { time: full }, accepts };
    },
  });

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

type Device = "thermometer" | "clock";

interface DeviceSet<D extends Device, B> {
  device: D;
  summary: string;
  body: z.ZodType<B>;
  /** the 200 answer's description */
  confirmed: string;
  /** what the 504 says was not confirmed: "the new {what}" */
  what: string;
  /** the request body → what is published on `ddr/devices/{device}/set`, and which reading confirms it */
  set: (body: B) => { payload: TopicInput<`${D}Set`>; accepts: (reading: unknown) => boolean };
}

/** PUT /api/devices/{device}: publish the new value, answer it once the device has published a reading of it. */
function deviceSetRoute<D extends Device, B>(
  api: ApiRegistry,
  deps: DeviceRoutesDeps,
  d: DeviceSet<D, B>,
): void {
  api.route(
    {
      method: "put",
      path: `/devices/${d.device}`,
      tag: "simulated devices",
      summary: d.summary,
      access: "admin",
      body: d.body,
      responses: {
        200: { description: d.confirmed, schema: d.body },
        504: { description: `the ${d.device} did not confirm` },
      },
    },
    async (req, res) => {
      const { payload, accepts } = d.set(parseBody(d.body, req.body));
      // listening before publishing, so a reading that comes at once is not missed
      const seen = deps.directory.awaitReading(d.device, accepts, deps.confirmTimeoutMs);
      await deps.bus.publish(topics.deviceSet(d.device), payload);
      if (!(await seen)) throw new HttpError(504, `the ${d.device} did not confirm the new ${d.what}`);
      res.json(payload);
    },
  );
}

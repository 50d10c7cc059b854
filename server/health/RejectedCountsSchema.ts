import { z } from "zod";
import { BROKER_REFUSALS, type RejectedCounts } from "../../shared/rejectedInput.js";

const count = z.number().int().min(0);

/** `rejected` in `GET /api/health`: the input this process refused since it started (shared/rejectedInput.ts). */
export const RejectedCountsSchema: z.ZodType<RejectedCounts> = z
  .object({
    mqtt: z
      .record(z.string(), count)
      .describe("MQTT payloads dropped for failing their schema, by topic family (cmd, sensors, ctrl, …)"),
    simTcp: count.describe("malformed or unknown frames on the sim's TCP port"),
    rest: count.describe("REST requests answered 400, 413 or 415 (bad body, parameter or content type)"),
    scene: count.describe("scene files refused"),
    map: count.describe("corrupt map files set aside"),
    broker: z
      .object(
        Object.fromEntries(BROKER_REFUSALS.map((why) => [why, count])) as Record<
          (typeof BROKER_REFUSALS)[number],
          typeof count
        >,
      )
      .strict()
      .describe(
        "connections, packets and subscriptions the embedded broker refused, by reason (pre-auth limits, sizes, credentials, ACL)",
      ),
  })
  .strict();

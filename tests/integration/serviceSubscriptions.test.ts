import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { SERVICE_ROLES, SERVICE_SUBSCRIBE, type ServiceRole } from "../../server/broker/serviceAccounts.js";
import { rejectedInput } from "../../shared/rejectedInput.js";
import { startTestSystem, type TestSystem } from "../helpers/testSystem.js";

/** A topic each role does not read (another role's traffic), to be refused like `#`. */
const NOT_READ: Record<ServiceRole, string> = {
  console: "ddr/ddr/move",
  cleaner: "ddr/devices/thermometer/set",
  robot: "ddr/ddr/cmd",
  sim: "ddr/devices/thermometer/set",
  devices: "ddr/ddr/event",
};

/**
 * Least privilege for the services' MQTT accounts (issue 15): on the embedded broker of a whole running
 * system (every component subscribed with its role's account, so its own subscriptions are inside the
 * rules), a connection with a role's account may subscribe to what the role reads and to nothing else:
 * `#`, `$SYS/#` and another role's topics are refused with SUBACK 0x80 and counted.
 */
describe("service accounts subscribe only to what their role reads", () => {
  let t: TestSystem;
  beforeAll(async () => {
    t = await startTestSystem();
  });
  afterAll(async () => {
    await t.stop();
  });

  it.each(SERVICE_ROLES)("%s: # and $SYS/# and another role's topic are refused", async (role) => {
    const bus = await t.system.connectBus(`probe-${role}`, role);
    const before = rejectedInput.snapshot().broker["subscribe-denied"];
    for (const filter of ["#", "$SYS/#", "ddr/#", "+/+/+", NOT_READ[role]])
      await expect(
        bus.subscribeUntyped(filter, () => {}),
        filter,
      ).rejects.toThrow(/Subscribe error/);
    expect(rejectedInput.snapshot().broker["subscribe-denied"] - before).toBe(5);
    for (const filter of SERVICE_SUBSCRIBE[role]) await bus.subscribeUntyped(filter, () => {});
  });

  it("a role may still subscribe to one robot's topic inside its filters", async () => {
    const bus = await t.system.connectBus("probe-robot-one", "robot");
    await bus.subscribeUntyped("ddr/ddr/move", () => {});
    await expect(bus.subscribeUntyped("ddr/ddr/+", () => {})).rejects.toThrow(/Subscribe error/);
  });
});

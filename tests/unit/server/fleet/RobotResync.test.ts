import { describe, expect, it } from "vitest";
import { addressedTo } from "../../../../server/fleet/addressedTo.js";
import { RobotResync } from "../../../../server/fleet/RobotResync.js";
import { silentLogger } from "../../../../shared/logger.js";
import { FakeBus } from "../devices/FakeBus.js";

const online = { component: "cleaner", online: true, at: 1 };
const sonar = (robot: string | undefined, distance: number | null) => ({
  origin: "sonar1",
  value: { distance },
  ts: 5,
  ...(robot ? { robot } : {}),
});

describe("RobotResync", () => {
  /** ddr2's resync; the default robot is `defaultRobot` (ddr: ddr2 has topics of its own) */
  const make = (linkUp: boolean, defaultRobot = "ddr") => {
    const bus = new FakeBus();
    const resync = new RobotResync({
      robotId: "ddr2",
      defaultRobot,
      bus,
      linkUp: () => linkUp,
      logger: silentLogger,
    });
    return { bus, resync };
  };

  it("tells a cleaner that comes online the link state and this robot's latest sonar readings", async () => {
    const { bus, resync } = make(true);
    await resync.start();
    bus.deliver("ddr/ddr2/sensors/sonar1", sonar("ddr2", 0.5));
    bus.deliver("ddr/ddr2/sensors/sonar2", { ...sonar(undefined, 3), origin: "sonar2" }); // on ddr2's topic: ddr2's
    bus.deliver("ddr/ddr2/sensors/sonar1", sonar("ddr3", 4)); // names another robot: not ddr2's
    bus.deliver("ddr/sensors/sonar1", sonar("ddr2", 1)); // the default robot's topic: not listened to
    bus.deliver("ddr/ddr3/sensors/sonar1", sonar("ddr3", 4)); // another robot's room
    expect(bus.sent).toEqual([]);
    bus.deliver("ddr/ddr2/presence/cleaner", online);
    expect(bus.sent).toEqual([
      { topic: "ddr/ddr2/event", payload: { type: "connection", connected: true }, retain: false },
      { topic: "ddr/ddr2/sensors/sonar1", payload: sonar("ddr2", 0.5), retain: true },
      {
        topic: "ddr/ddr2/sensors/sonar2",
        payload: { ...sonar(undefined, 3), origin: "sonar2" },
        retain: true,
      },
    ]);
  });

  it("says nothing of a link that is down, nor when the cleaner goes offline or another robot's comes", async () => {
    const { bus, resync } = make(false);
    await resync.start();
    bus.deliver("ddr/ddr2/presence/cleaner", online);
    bus.deliver("ddr/ddr2/presence/cleaner", { ...online, online: false });
    bus.deliver("ddr/ddr3/presence/cleaner", online);
    expect(bus.sent).toEqual([]);
  });

  it("as the default robot, keeps the 2018 topics and takes sonars naming no robot as its own", async () => {
    const { bus, resync } = make(false, "ddr2");
    await resync.start();
    bus.deliver("ddr/sensors/sonar1", sonar(undefined, 0.3)); // a 2018 sonar in the room
    bus.deliver("ddr/sensors/sonar2", { ...sonar("ddr3", 1), origin: "sonar2" }); // another robot's: ignored
    bus.deliver("ddr/ddr2/sensors/sonar2", { ...sonar("ddr2", 1), origin: "sonar2" }); // not its topic
    bus.deliver("ddr/ddr2/presence/cleaner", online);
    expect(bus.sent).toEqual([{ topic: "ddr/sensors/sonar1", payload: sonar(undefined, 0.3), retain: true }]);
  });
});

describe("addressedTo", () => {
  it.each([
    ["ddr2", "ddr2", true],
    ["ddr3", "ddr2", false],
    [undefined, "ddr", true],
    [undefined, "ddr2", true],
  ] as const)("a payload naming %s on %s's topic → %s", (robot, me, expected) => {
    expect(addressedTo(robot, me)).toBe(expected);
  });
});

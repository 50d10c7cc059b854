import { describe, expect, it } from "vitest";
import { topicFamily } from "../../../../server/health/topicFamily.js";
import { BROKER_REFUSALS, RejectedInput } from "../../../../shared/rejectedInput.js";
import { topics } from "../../../../shared/topics.js";

describe("topicFamily", () => {
  it.each([
    [topics.cmd("ddr"), "cmd"],
    ["ddr/+/cmd", "cmd"],
    [topics.cmdReply("ddr2"), "cmdReply"],
    ["ddr/+/cmd/reply", "cmdReply"],
    [topics.roomCmd("ddr"), "roomCmd"],
    [topics.simCtrl("ddr2"), "simCtrl"],
    [topics.simCtrlReply("ddr"), "simCtrlReply"],
    [topics.move("ddr"), "move"],
    [topics.event("ddr"), "event"],
    ["ddr/+/state", "state"],
    [topics.settings("ddr"), "settings"],
    ["ddr/+/log", "log"],
    [topics.sensor("thermometer"), "sensors"],
    ["ddr/sensors/+", "sensors"],
    [topics.ctrl("hueLamp"), "ctrl"],
    [topics.roomSonar("ddr2", "ddr", "sonar1"), "sensors"],
    ["ddr/+/sensors/+", "sensors"],
    [topics.robotCtrl("ddr2", "ddr", "blinker"), "ctrl"],
    ["ddr/+/ctrl/+", "ctrl"],
    [topics.deviceSet("clock"), "deviceSet"],
    [topics.hueLampStatus(), "hueLampStatus"],
    [topics.hueMockLights(), "hueMockLights"],
    [topics.hueMockLinkButton(), "hueLinkButton"],
    [topics.presence("ddr", "cleaner"), "presence"],
    ["ddr/+/presence/+", "presence"],
    [topics.housePresence("console"), "presence"],
    ["ddr/presence/+", "presence"],
    ["ddr/ddr/unknown", "other"],
    ["#", "other"],
    ["elsewhere/ddr/cmd", "other"],
  ])("%s → %s", (filter, family) => {
    expect(topicFamily(filter)).toBe(family);
  });
});

describe("RejectedInput", () => {
  it("counts MQTT payloads by family and the rest by kind, and sums them", () => {
    const r = new RejectedInput();
    const noBroker = Object.fromEntries(BROKER_REFUSALS.map((why) => [why, 0]));
    expect(r.snapshot()).toEqual({ mqtt: {}, simTcp: 0, rest: 0, scene: 0, map: 0, broker: noBroker });
    r.countMqtt("sensors");
    r.countMqtt("cmd");
    r.countMqtt("sensors");
    r.count("simTcp");
    r.count("map");
    r.countBroker("pre-auth-bytes");
    expect(r.snapshot()).toEqual({
      mqtt: { cmd: 1, sensors: 2 },
      simTcp: 1,
      rest: 0,
      scene: 0,
      map: 1,
      broker: { ...noBroker, "pre-auth-bytes": 1 },
    });
    expect(Object.keys(r.snapshot().mqtt)).toEqual(["cmd", "sensors"]);
    expect(r.total()).toBe(6);
  });
});

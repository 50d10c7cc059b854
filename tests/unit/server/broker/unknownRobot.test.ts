import { describe, expect, it } from "vitest";
import { unknownRobot } from "../../../../server/broker/unknownRobot.js";

const known = new Set(["ddr", "ddr2"]);

describe("unknownRobot", () => {
  it.each([
    ["a known robot's topic", "ddr/ddr2/state"],
    ["a known robot's presence", "ddr/ddr/presence/cleaner"],
    ["a wildcard in the robot level", "ddr/+/state"],
    ["a filter of everything under ddr", "ddr/#"],
    ["the house's sensors", "ddr/sensors/thermometer"],
    ["the default robot's sonar", "ddr/sensors/sonar1"],
    ["the house's ctrl", "ddr/ctrl/hueLamp"],
    ["the house's devices", "ddr/devices/hueMock/lights"],
    ["a house component's presence", "ddr/presence/console"],
    ["another root (Home Assistant's discovery)", "homeassistant/vacuum/ddr_x/vacuum/config"],
    ["the root alone", "ddr"],
  ])("passes %s", (_what, topic) => {
    expect(unknownRobot(topic, known)).toBeNull();
  });

  it.each([
    ["a made-up robot's retained state", "ddr/made-up/state", "made-up"],
    ["a made-up robot's presence", "ddr/x/presence/robot", "x"],
    ["a made-up robot's sonar", "ddr/ddr3/sensors/sonar1", "ddr3"],
    ["a two-level topic", "ddr/ghost", "ghost"],
    ["a level no robot id could be", "ddr/NOT A ROBOT/state", "NOT A ROBOT"],
  ])("names the robot of %s", (_what, topic, robot) => {
    expect(unknownRobot(topic, known)).toBe(robot);
  });
});

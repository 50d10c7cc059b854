import { describe, expect, it } from "vitest";
import { topicMatches } from "../../../server/mqtt/topicMatches.js";
import {
  assertRobotId,
  BROWSER_SUBSCRIBE_FILTERS,
  CTRL_TARGETS,
  InvalidRobotIdError,
  SONAR_NAMES,
  topics,
} from "../../../shared/topics.js";

describe("topics", () => {
  it("builds the documented topics", () => {
    expect(topics.cmd("ddr")).toBe("ddr/ddr/cmd");
    expect(topics.cmdReply("ddr")).toBe("ddr/ddr/cmd/reply");
    expect(topics.move("ddr-2")).toBe("ddr/ddr-2/move");
    expect(topics.state("ddr")).toBe("ddr/ddr/state");
    expect(topics.sensor("sonar1")).toBe("ddr/sensors/sonar1");
    expect(topics.ctrl("hueLamp")).toBe("ddr/ctrl/hueLamp");
  });

  it("keeps the 2018 names for the default robot's sonars and ctrl, and gives every other robot its own", () => {
    expect(topics.roomSonar("ddr", "ddr", "sonar1")).toBe("ddr/sensors/sonar1");
    expect(topics.roomSonar("ddr2", "ddr", "sonar2")).toBe("ddr/ddr2/sensors/sonar2");
    expect(topics.roomSonar("ddr", "kitchen", "sonar1")).toBe("ddr/ddr/sensors/sonar1"); // ddr not the default
    expect(topics.robotCtrl("ddr", "ddr", "blinker")).toBe("ddr/ctrl/blinker");
    expect(topics.robotCtrl("ddr2", "ddr", "hueLamp")).toBe("ddr/ddr2/ctrl/hueLamp");
    expect(topics.robotCtrl("ddr-3", "ddr", "robotLed")).toBe("ddr/ddr-3/ctrl/robotLed");
  });

  it("routes a robot's sonars and ctrl to its topics only: no other robot's topic, no house-wide sensor", () => {
    const robots = ["ddr", "ddr2", "sensors", "ctrl"];
    const all = robots.flatMap((r) => [
      ...SONAR_NAMES.map((n) => ({ robot: r, topic: topics.roomSonar(r, "ddr", n) })),
      ...CTRL_TARGETS.map((t) => ({ robot: r, topic: topics.robotCtrl(r, "ddr", t) })),
    ]);
    expect(new Set(all.map((a) => a.topic)).size).toBe(all.length);
    for (const { robot, topic } of all) {
      // the house-wide filters catch the default robot's only, so another robot never hears them
      const houseWide = topicMatches("ddr/sensors/+", topic) || topicMatches("ddr/ctrl/+", topic);
      expect(houseWide, topic).toBe(robot === "ddr");
      expect(topicMatches("ddr/sensors/thermometer", topic)).toBe(false);
      // and a browser may read every one of them
      expect(
        BROWSER_SUBSCRIBE_FILTERS.some((f) => topicMatches(f, topic)),
        topic,
      ).toBe(true);
    }
  });

  it.each(["", "DDR", "a/b", "+", "#", "x".repeat(33), "ddr/#", "ddr\u0000"])("refuses robot id %j", (id) => {
    expect(() => assertRobotId(id)).toThrow(InvalidRobotIdError);
    expect(() => topics.move(id)).toThrow(/must match/);
    expect(() => topics.roomSonar(id, "ddr", "sonar1")).toThrow(/must match/);
    expect(() => topics.robotCtrl("ddr", id, "blinker")).toThrow(/must match/);
  });
});

import { describe, expect, it } from "vitest";
import { assertRobotId, InvalidRobotIdError, topics } from "../../../shared/topics.js";

describe("topics", () => {
  it("builds the documented topics", () => {
    expect(topics.cmd("ddr")).toBe("ddr/ddr/cmd");
    expect(topics.cmdReply("ddr")).toBe("ddr/ddr/cmd/reply");
    expect(topics.move("ddr-2")).toBe("ddr/ddr-2/move");
    expect(topics.state("ddr")).toBe("ddr/ddr/state");
    expect(topics.sensor("sonar1")).toBe("ddr/sensors/sonar1");
    expect(topics.ctrl("hueLamp")).toBe("ddr/ctrl/hueLamp");
  });

  it.each(["", "DDR", "a/b", "+", "#", "x".repeat(33), "ddr/#", "ddr\u0000"])("refuses robot id %j", (id) => {
    expect(() => assertRobotId(id)).toThrow(InvalidRobotIdError);
    expect(() => topics.move(id)).toThrow(/must match/);
  });
});

import { describe, expect, it } from "vitest";
import { ConfigError, loadConfig } from "../../../server/config.js";

/** ROBOTS, SCENES, HUE_LIGHTS and the MQTT TLS variables: defaults, how they depend on each other, errors. */
describe("fleet and TLS configuration", () => {
  it("is one robot, ROBOT_ID, in SCENE by default", () => {
    const c = loadConfig({});
    expect(c).toMatchObject({ robotId: "ddr", robots: ["ddr"], scenes: ["sim/scenes/furnished-10x10.json"] });
    expect(c.hueLights).toBeUndefined();
    expect(loadConfig({ ROBOT_ID: "kitchen", SCENE: "a.json" })).toMatchObject({
      robots: ["kitchen"],
      scenes: ["a.json"],
    });
  });

  it("reads ROBOTS, makes the first the default robot, and gives every robot SCENE or its own SCENES", () => {
    expect(loadConfig({ ROBOTS: "ddr2, ddr3", SCENE: "x.json" })).toMatchObject({
      robotId: "ddr2",
      robots: ["ddr2", "ddr3"],
      scenes: ["x.json", "x.json"],
    });
    expect(loadConfig({ ROBOTS: "a,b", ROBOT_ID: "b", SCENES: "a.json,b.json" })).toMatchObject({
      robotId: "b",
      scenes: ["a.json", "b.json"],
    });
    expect(loadConfig({ ROBOTS: "a,b,c", SCENES: "one.json" }).scenes).toEqual([
      "one.json",
      "one.json",
      "one.json",
    ]);
  });

  it("reads HUE_LIGHTS as robot → light, and the TLS variables", () => {
    expect(loadConfig({ ROBOTS: "ddr,ddr2", HUE_LIGHTS: "ddr:1, ddr2:12" }).hueLights).toEqual({
      ddr: "1",
      ddr2: "12",
    });
    expect(loadConfig({})).toMatchObject({ mqttRejectUnauthorized: true });
    expect(
      loadConfig({
        MQTT_CA: "ca.pem",
        MQTT_CERT: "c.pem",
        MQTT_KEY: "k.pem",
        MQTT_REJECT_UNAUTHORIZED: "false",
      }),
    ).toMatchObject({ mqttCa: "ca.pem", mqttCert: "c.pem", mqttKey: "k.pem", mqttRejectUnauthorized: false });
  });

  it("takes typed overrides as startSystem passes them", () => {
    expect(
      loadConfig({}, { robots: ["a", "b"], scenes: ["a.json", "b.json"], hueLights: { b: "2" } }),
    ).toMatchObject({
      robotId: "a",
      robots: ["a", "b"],
      scenes: ["a.json", "b.json"],
      hueLights: { b: "2" },
    });
  });

  it.each([
    [
      { ROBOTS: "ddr,Kitchen" },
      /^ROBOTS: must be 1-32 lowercase letters, digits or '-' \(got "ddr,Kitchen"\)$/,
    ],
    [{ ROBOTS: "ddr,ddr" }, /^ROBOTS: names a robot twice/],
    [{ ROBOTS: " , " }, /^ROBOTS: names no robot/],
    [{ ROBOTS: "a,b", ROBOT_ID: "c" }, /^ROBOT_ID: "c" is not one of ROBOTS \(a, b\)$/],
    [{ ROBOTS: "a,b,c", SCENES: "1.json,2.json" }, /^SCENES: names 2 scenes for 3 robots/],
    [{ HUE_LIGHTS: "ddr=1" }, /^HUE_LIGHTS: "ddr=1" is not robot:light, like ddr:1/],
    [{ HUE_LIGHTS: "ddr:1,ddr:2" }, /^HUE_LIGHTS: names robot ddr twice/],
    [{ HUE_LIGHTS: "ddr2:2" }, /^HUE_LIGHTS: robot ddr2 is not one of ROBOTS \(ddr\)$/],
    [{ MQTT_REJECT_UNAUTHORIZED: "no" }, /^MQTT_REJECT_UNAUTHORIZED: must be true or false/],
  ])("refuses %j with one line naming the variable", (env, message) => {
    expect(() => loadConfig(env)).toThrow(ConfigError);
    expect(() => loadConfig(env)).toThrow(message);
  });
});

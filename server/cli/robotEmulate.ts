/**
 * `npm run robot:emulate`: a physical robot, emulated on top of the sim (docs/physical-robot.md). Run the
 * system with ROBOT=physical, then this: it connects to the broker as the robot, to the sim as its body, and
 * prints its LED as the blinker drives it. A process entry like server/main.ts: it reads the environment
 * (the same variables as the system: MQTT_URL or MQTT_HOST/MQTT_PORT, MQTT_USERNAME/MQTT_PASSWORD or
 * DATA_DIR's generated secrets, SIM_HOST, SIM_PORT, ROBOT_ID, ROBOTS) and its flags, which win.
 */
import { existsSync } from "node:fs";
import path from "node:path";
import { parseArgs } from "node:util";
import { RealClock } from "../../shared/clock.js";
import { ROBOT_ID_RE, topics } from "../../shared/topics.js";
import { ConfigError, loadConfig } from "../config.js";
import { loadOrCreateSecrets } from "../credentials.js";
import { createLogger } from "../logger.js";
import { MqttBus } from "../mqtt/MqttBus.js";
import { PhysicalRobotEmulator } from "../robot/PhysicalRobotEmulator.js";
import { cliArgs, runCli } from "./cliArgs.js";

const USAGE = `usage: npm run robot:emulate -- [--robot ID] [--mqtt-url mqtt://HOST:PORT] [--sim-host HOST] [--sim-port PORT]

Start the system with ROBOT=physical first (same DATA_DIR, or MQTT_USERNAME and MQTT_PASSWORD).
`;

async function main(): Promise<number> {
  const cli = cliArgs("robot:emulate", USAGE, () => {
    const { values } = parseArgs({
      options: {
        robot: { type: "string" },
        "mqtt-url": { type: "string" },
        "sim-host": { type: "string" },
        "sim-port": { type: "string" },
        help: { type: "boolean" },
      },
      strict: true,
    });
    return values.help ? "help" : values;
  });
  if (!cli.ok) return cli.exit;
  const flags = cli.args;
  let config;
  try {
    config = loadConfig({
      ...process.env,
      ...(flags["mqtt-url"] ? { MQTT_URL: flags["mqtt-url"] } : {}),
      ...(flags["sim-host"] ? { SIM_HOST: flags["sim-host"] } : {}),
      ...(flags["sim-port"] ? { SIM_PORT: flags["sim-port"] } : {}),
    });
  } catch (err) {
    if (err instanceof ConfigError) {
      process.stderr.write(`robot:emulate: bad configuration: ${err.message}\n`);
      return 2;
    }
    throw err;
  }
  let account: { username: string; password: string };
  if (config.mqttUsername && config.mqttPassword)
    account = { username: config.mqttUsername, password: config.mqttPassword };
  else if (existsSync(path.join(config.dataDir, "secrets.json")))
    account = (await loadOrCreateSecrets(config.dataDir)).mqtt;
  else {
    process.stderr.write(
      `robot:emulate: no MQTT account: set MQTT_USERNAME and MQTT_PASSWORD, or DATA_DIR to the system's\n`,
    );
    return 2;
  }

  const log = createLogger(config.logLevel).child({ component: "robot-emulator" });
  const clock = new RealClock(config.simSpeed);
  // --robot names the robot emulated. In the system's fleet (ROBOTS) it must be one of it, and only the
  // default robot (ROBOT_ID) keeps the 2018 LED and sonar topics; alone, it is its own default robot (the
  // system it serves runs with ROBOT_ID set to it), as before fleets.
  const robotId = flags.robot ?? config.robotId;
  if (!ROBOT_ID_RE.test(robotId)) {
    process.stderr.write(
      `robot:emulate: --robot: "${robotId.slice(0, 40)}" must match ${ROBOT_ID_RE.source}\n`,
    );
    return 2;
  }
  const inFleet = config.robots.includes(robotId);
  if (!inFleet && config.robots.length > 1) {
    process.stderr.write(
      `robot:emulate: --robot: "${robotId}" is not one of ROBOTS (${config.robots.join(", ")})\n`,
    );
    return 2;
  }
  const defaultRobot = inFleet ? config.robotId : robotId;
  const mqttUrl =
    config.mqttUrl ??
    `mqtt://${config.mqttHost === "0.0.0.0" ? "127.0.0.1" : config.mqttHost}:${config.mqttPort}`;
  const bus = new MqttBus({
    url: mqttUrl,
    clientId: `ddr-robot-${robotId}-${process.pid}`,
    ...account,
    logger: log.child({ part: "mqtt" }),
    // docs/physical-robot.md §2: the broker tells the cleaner when the robot vanishes without a goodbye.
    will: {
      topic: topics.event(robotId),
      payload: JSON.stringify({ type: "connection", connected: false }),
      retain: false,
    },
  });
  await bus.start();
  const simHost = config.simHost === "0.0.0.0" ? "127.0.0.1" : config.simHost;
  const emulator = new PhysicalRobotEmulator({
    robotId,
    defaultRobot,
    simHost,
    simPort: config.simPort,
    bus,
    clock,
    logger: log,
    onLed: (on) => process.stdout.write(`${new Date().toISOString()} LED ${on ? "on" : "off"}\n`),
  });
  await emulator.start();
  process.stdout.write(
    `robot ${robotId} emulated: MQTT ${mqttUrl}, body = sim ${simHost}:${config.simPort}\n`,
  );

  await new Promise<void>((resolve) => {
    process.once("SIGINT", resolve);
    process.once("SIGTERM", resolve);
  });
  await emulator.stop();
  await bus.stop();
  const changes = emulator.ledChanges;
  process.stdout.write(
    `LED: ${changes} change${changes === 1 ? "" : "s"}, last ${emulator.led === null ? "never set" : emulator.led ? "on" : "off"}\n`,
  );
  return 0;
}

runCli("robot:emulate", main);

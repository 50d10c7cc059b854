/**
 * Every MQTT topic of the system (ARCHITECTURE.md §3). Build topics only through these functions:
 * they validate the robot id before it goes into a topic string, so a hostile id can never add levels
 * or wildcards. Each returns a `Topic` of shared/topicTable.ts, which pairs it with its payload's schema.
 */
import type { Topic } from "./topicTable.js";

/** The table's topic of a house-wide sensor: the sonars share one (their payloads are alike). */
type SensorTopic<N extends SensorName> = N extends "thermometer" | "clock" ? N : "sonar";

export const ROBOT_ID_RE = /^[a-z0-9-]{1,32}$/;
export const DEFAULT_ROBOT_ID = "ddr";

export class InvalidRobotIdError extends Error {
  constructor(id: string) {
    super(`robot id "${id.slice(0, 40)}" must match ${ROBOT_ID_RE.source}`);
    this.name = "InvalidRobotIdError";
  }
}

export function assertRobotId(id: string): string {
  if (!ROBOT_ID_RE.test(id)) throw new InvalidRobotIdError(id);
  return id;
}

export const SENSOR_NAMES = ["sonar1", "sonar2", "thermometer", "clock"] as const;
export type SensorName = (typeof SENSOR_NAMES)[number];
/** The room's sonars, which are per robot in a fleet (each robot has a room of its own). */
export const SONAR_NAMES = ["sonar1", "sonar2"] as const;
export type SonarName = (typeof SONAR_NAMES)[number];

export const CTRL_TARGETS = ["blinker", "hueLamp", "robotLed"] as const;
export type CtrlTarget = (typeof CTRL_TARGETS)[number];

/** Components that run once per robot, each on its own MQTT connection with a last will. */
export const ROBOT_COMPONENTS = ["cleaner", "blinker", "robot", "sim"] as const;
export type RobotComponent = (typeof ROBOT_COMPONENTS)[number];
/** Components that run once per deployment (thermometer, clock and lamp are the house's, not a robot's). */
export const HOUSE_COMPONENTS = ["console", "devices"] as const;
export type HouseComponent = (typeof HOUSE_COMPONENTS)[number];

export const topics = {
  /** console → cleaner: START / STOP */
  cmd: (robot: string) => `ddr/${assertRobotId(robot)}/cmd` as Topic<"cmd">,
  /** cleaner → console: the answer to one command, matched by id */
  cmdReply: (robot: string) => `ddr/${assertRobotId(robot)}/cmd/reply` as Topic<"cmdReply">,
  /** console → cleaner: carry the robot back, load another room (shared/messages RoomCmd); answered on cmdReply */
  roomCmd: (robot: string) => `ddr/${assertRobotId(robot)}/room/cmd` as Topic<"roomCmd">,
  /** cleaner → sim: the same RoomCmd, once the cleaner has made sure no run is going on */
  simCtrl: (robot: string) => `ddr/${assertRobotId(robot)}/sim/ctrl` as Topic<"simCtrl">,
  /** sim → cleaner: the answer to a simCtrl, matched by id (CmdReply) */
  simCtrlReply: (robot: string) => `ddr/${assertRobotId(robot)}/sim/ctrl/reply` as Topic<"simCtrlReply">,
  /** cleaner → robot adapter: one move */
  move: (robot: string) => `ddr/${assertRobotId(robot)}/move` as Topic<"move">,
  /** robot adapter → cleaner: collisions, move completions, connection changes */
  event: (robot: string) => `ddr/${assertRobotId(robot)}/event` as Topic<"event">,
  /** cleaner → everyone (retained): the robot's whole state */
  state: (robot: string) => `ddr/${assertRobotId(robot)}/state` as Topic<"state">,
  /** console → cleaner, blinker (retained): the settings an admin changed (shared/settings.ts) */
  settings: (robot: string) => `ddr/${assertRobotId(robot)}/settings` as Topic<"settings">,
  /** cleaner → console, browsers: the event log ("bumped into table at (3,2)") */
  log: (robot: string) => `ddr/${assertRobotId(robot)}/log` as Topic<"log">,
  /** sim → browsers (retained): the scene being simulated, for drawing */
  scene: (robot: string) => `ddr/${assertRobotId(robot)}/scene` as Topic<"scene">,
  /** sim → browsers: ground-truth snapshots for the 3D view, ~20 per second while anything moves */
  sim: (robot: string) => `ddr/${assertRobotId(robot)}/sim` as Topic<"sim">,
  /**
   * The house-wide sensor topics, the 2018 names: the thermometer and the clock (everyone's), and the sonars
   * of the default robot's room. Publish or subscribe a robot's sonars through `roomSonar`.
   */
  sensor: <N extends SensorName>(name: N) => `ddr/sensors/${name}` as Topic<SensorTopic<N>>,
  /**
   * Robot `robot`'s room sonar: the default robot's (ROBOT_ID) on the 2018 name `ddr/sensors/sonarN`, every
   * other robot's on `ddr/{robot}/sensors/sonarN`, so in a fleet a reading reaches only its own robot's
   * cleaner and resync, not every robot's (docs/fleet.md). Same payload either way, `robot` set.
   */
  roomSonar: (robot: string, defaultRobot: string, name: SonarName): Topic<"sonar" | "robotSonar"> =>
    assertRobotId(robot) === assertRobotId(defaultRobot)
      ? (`ddr/sensors/${name}` as Topic<"sonar">)
      : (`ddr/${robot}/sensors/${name}` as Topic<"robotSonar">),
  /** console → a virtual device: set its value (the simulated-devices panel) */
  deviceSet: <D extends "thermometer" | "clock">(device: D) =>
    `ddr/devices/${device}/set` as Topic<`${D}Set`>,
  /** The house-wide ctrl topics, the 2018 names, which the default robot's blinker and lamp use: see `robotCtrl`. */
  ctrl: (target: CtrlTarget) => `ddr/ctrl/${target}` as Topic<"ctrl">,
  /**
   * Robot `robot`'s ctrlMsg / ctrlEvent: the default robot's on the 2018 name `ddr/ctrl/{target}`, every other
   * robot's on `ddr/{robot}/ctrl/{target}` (why: `roomSonar`).
   */
  robotCtrl: (robot: string, defaultRobot: string, target: CtrlTarget): Topic<"ctrl" | "robotCtrl"> =>
    assertRobotId(robot) === assertRobotId(defaultRobot)
      ? (`ddr/ctrl/${target}` as Topic<"ctrl">)
      : (`ddr/${robot}/ctrl/${target}` as Topic<"robotCtrl">),
  /** Hue adapter → cleaner, console (retained): whether the bridge answers for the lamp, its state, the last error */
  hueLampStatus: () => "ddr/devices/hueLamp/status" as Topic<"hueLampStatus">,
  /** a robot's component → everyone (retained, and its last will): online or not (shared/messages Presence) */
  presence: (robot: string, component: RobotComponent) =>
    `ddr/${assertRobotId(robot)}/presence/${component}` as Topic<"presence">,
  /** a house-wide component → everyone (retained, and its last will) */
  housePresence: (component: HouseComponent) => `ddr/presence/${component}` as Topic<"housePresence">,
  /** embedded mock Hue bridge → console (retained): its lights as the bridge holds them, the live lamp */
  hueMockLights: () => "ddr/devices/hueMock/lights" as Topic<"hueMockLights">,
  /** console → Home Assistant (retained): the robot as HA's MQTT vacuum reads it (docs/home-assistant.md) */
  haState: (robot: string) => `ddr/${assertRobotId(robot)}/ha/state` as Topic<"haState">,
  /** Home Assistant → console: START / STOP from HA's vacuum entity, `{"cmd":"start"}` */
  haCmd: (robot: string) => `ddr/${assertRobotId(robot)}/ha/cmd` as Topic<"haCmd">,
  /** console → embedded mock Hue bridge: press its link button (pairing, `npm run hue:pair`) */
  hueMockLinkButton: () => "ddr/devices/hueMock/linkbutton" as Topic<"hueMockLinkButton">,
} as const;

/** Topic filters a logged-in browser may subscribe to (read-only, never publish). */
export const BROWSER_SUBSCRIBE_FILTERS = [
  "ddr/+/state",
  "ddr/+/log",
  "ddr/+/scene",
  "ddr/+/sim",
  "ddr/sensors/+",
  "ddr/ctrl/+",
  "ddr/+/sensors/+",
  "ddr/+/ctrl/+",
  "ddr/devices/hueLamp/status",
  "ddr/+/presence/+",
  "ddr/presence/+",
] as const;

/**
 * The browser topics (of BROWSER_SUBSCRIBE_FILTERS) whose publishers retain them: state, scene, sim
 * snapshots, sensor readings, the Hue lamp's status (the log and ctrl events are not retained). The
 * console's browser bridge (server/console/BrowserBridge.ts) cannot read this off the wire: a broker clears
 * RETAIN on what it forwards to an established subscription (MQTT 3.1.1 §3.3.1.3), so it keeps the latest
 * message of these topics as retained, as the external broker does.
 */
export const BROWSER_RETAINED_FILTERS = [
  "ddr/+/state",
  "ddr/+/scene",
  "ddr/+/sim",
  "ddr/sensors/+",
  "ddr/+/sensors/+",
  "ddr/devices/hueLamp/status",
] as const;

import { BROWSER_SUBSCRIBE_FILTERS, type CtrlTarget } from "../../shared/topics.js";

/**
 * The services' MQTT accounts on the embedded broker: one per role, each allowed to publish only its own
 * topics (ARCHITECTURE §3 "from → to"). The broker refuses any other publish and closes the connection, so a
 * leaked device password cannot, say, send moves to the robot: only the cleaner publishes `ddr/+/move`,
 * only the console `ddr/+/cmd` and `ddr/+/settings`. Each role may say only its own components' presence
 * (`ddr/{robot}/presence/{component}`, `ddr/presence/{component}`), also as a last will. The sonars and
 * the ctrl messages are the default robot's on the 2018 names and every other robot's under its id
 * (`ddr/{robot}/sensors/sonarN`, `ddr/{robot}/ctrl/…`, shared/topics.ts), so a role gets both. Filters use
 * MQTT syntax (`+` one level).
 */
export const SERVICE_ROLES = ["console", "cleaner", "robot", "sim", "devices"] as const;
export type ServiceRole = (typeof SERVICE_ROLES)[number];

/** the room's sonars: the default robot's on the 2018 names, every other robot's under its id */
const SONARS = ["ddr/sensors/sonar1", "ddr/sensors/sonar2", "ddr/+/sensors/sonar1", "ddr/+/sensors/sonar2"];
/** a ctrl target's topics, likewise */
const ctrlOf = (target: CtrlTarget) => [`ddr/ctrl/${target}`, `ddr/+/ctrl/${target}`];

export const SERVICE_PUBLISH: Record<ServiceRole, readonly string[]> = {
  console: [
    "ddr/+/cmd",
    "ddr/+/room/cmd",
    "ddr/+/settings",
    "ddr/devices/thermometer/set",
    "ddr/devices/clock/set",
    "ddr/devices/hueMock/linkbutton",
    "ddr/presence/console",
  ],
  // the blinker runs in the cleaner's role: it drives the Hue lamp or the robot's LED
  cleaner: [
    "ddr/+/move",
    "ddr/+/state",
    "ddr/+/log",
    "ddr/+/cmd/reply",
    "ddr/+/sim/ctrl",
    ...ctrlOf("blinker"),
    ...ctrlOf("hueLamp"),
    ...ctrlOf("robotLed"),
    "ddr/+/presence/cleaner",
    "ddr/+/presence/blinker",
  ],
  // the robot adapter (or a physical robot) and the room's sonars it reports
  robot: ["ddr/+/event", ...SONARS, "ddr/+/presence/robot"],
  sim: ["ddr/+/scene", "ddr/+/sim", "ddr/+/sim/ctrl/reply", "ddr/+/presence/sim"],
  devices: [
    "ddr/sensors/thermometer",
    "ddr/sensors/clock",
    "ddr/devices/hueLamp/status",
    "ddr/devices/hueMock/lights",
    "ddr/presence/devices",
  ],
};

/**
 * Topic filters each role may subscribe to: what its components read, nothing else (least privilege): a
 * leaked device password cannot watch the commands, and no account reads `#` or `$SYS/#`. A subscription
 * outside these is refused (SUBACK 0x80), logged and counted (`rejected.broker["subscribe-denied"]`); a
 * component that starts to read a new topic must add it here.
 */
export const SERVICE_SUBSCRIBE: Record<ServiceRole, readonly string[]> = {
  // the robot directory, and the browsers' read-only topics it bridges from a broker in another process
  console: [
    "ddr/+/state",
    "ddr/+/log",
    "ddr/+/cmd/reply",
    "ddr/+/presence/+",
    "ddr/presence/+",
    "ddr/sensors/thermometer",
    "ddr/sensors/clock",
    ...BROWSER_SUBSCRIBE_FILTERS,
  ],
  // the cleaner and its blinker
  cleaner: [
    "ddr/+/cmd",
    "ddr/+/room/cmd",
    "ddr/+/sim/ctrl/reply",
    "ddr/+/event",
    "ddr/+/settings",
    ...SONARS,
    "ddr/sensors/thermometer",
    "ddr/sensors/clock",
    ...ctrlOf("blinker"),
    ...ctrlOf("hueLamp"),
    ...ctrlOf("robotLed"),
    "ddr/devices/hueLamp/status",
  ],
  // the robot adapter and its resync (sonars, the cleaner's presence), or a physical robot and its LED
  robot: ["ddr/+/move", ...SONARS, "ddr/+/presence/cleaner", ...ctrlOf("robotLed")],
  // the sim: carry-backs and room switches from the cleaner; its run recorder (server/replay/RunRecorder.ts)
  // reads what the cleaner was told and did, and a physical robot's recorder (PlaybackRecorder) its moves and
  // what the robot reported
  sim: [
    "ddr/+/sim/ctrl",
    "ddr/+/cmd",
    "ddr/+/cmd/reply",
    "ddr/+/state",
    "ddr/+/move",
    "ddr/+/event",
    "ddr/+/settings",
    "ddr/sensors/thermometer",
    "ddr/sensors/clock",
  ],
  // the virtual thermometer and clock (their set commands), the mock bridge's link button, the Hue adapters
  devices: [
    "ddr/devices/thermometer/set",
    "ddr/devices/clock/set",
    "ddr/devices/hueMock/linkbutton",
    ...ctrlOf("hueLamp"),
  ],
};

/** `robot-emulator` → robot, `console` → console; null for a name of no role */
export function roleOfComponent(component: string): ServiceRole | null {
  return SERVICE_ROLES.find((r) => component === r || component.startsWith(`${r}-`)) ?? null;
}

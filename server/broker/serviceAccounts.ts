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

export const SERVICE_PUBLISH: Record<ServiceRole, readonly string[]> = {
  console: [
    "ddr/+/cmd",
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
    "ddr/ctrl/blinker",
    "ddr/ctrl/hueLamp",
    "ddr/ctrl/robotLed",
    "ddr/+/ctrl/blinker",
    "ddr/+/ctrl/hueLamp",
    "ddr/+/ctrl/robotLed",
    "ddr/+/presence/cleaner",
    "ddr/+/presence/blinker",
  ],
  // the robot adapter (or a physical robot) and the room's sonars it reports
  robot: [
    "ddr/+/event",
    "ddr/sensors/sonar1",
    "ddr/sensors/sonar2",
    "ddr/+/sensors/sonar1",
    "ddr/+/sensors/sonar2",
    "ddr/+/presence/robot",
  ],
  sim: ["ddr/+/scene", "ddr/+/sim", "ddr/+/presence/sim"],
  devices: [
    "ddr/sensors/thermometer",
    "ddr/sensors/clock",
    "ddr/devices/hueLamp/status",
    "ddr/devices/hueMock/lights",
    "ddr/presence/devices",
  ],
};

/** `robot-emulator` → robot, `console` → console; null for a name of no role */
export function roleOfComponent(component: string): ServiceRole | null {
  return SERVICE_ROLES.find((r) => component === r || component.startsWith(`${r}-`)) ?? null;
}

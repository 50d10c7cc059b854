/**
 * The family of a subscription's topic filter, for the rejected-input counters: `ddr/ddr/cmd` → `cmd`,
 * `ddr/sensors/thermometer` → `sensors`, `ddr/devices/clock/set` → `deviceSet`. A family names what kind
 * of message was refused, whichever robot or sensor it was for (shared/topics.ts lists them all).
 */
const FIXED: ReadonlyArray<readonly [RegExp, string]> = [
  [/^ddr\/sensors\/[^/]+$/, "sensors"],
  [/^ddr\/ctrl\/[^/]+$/, "ctrl"],
  // a fleet robot's own sonars and ctrl (shared/topics.ts roomSonar, robotCtrl)
  [/^ddr\/[^/]+\/sensors\/[^/]+$/, "sensors"],
  [/^ddr\/[^/]+\/ctrl\/[^/]+$/, "ctrl"],
  [/^ddr\/devices\/(thermometer|clock|\+)\/set$/, "deviceSet"],
  [/^ddr\/devices\/hueLamp\/status$/, "hueLampStatus"],
  [/^ddr\/devices\/hueMock\/lights$/, "hueMockLights"],
  [/^ddr\/devices\/hueMock\/linkbutton$/, "hueLinkButton"],
  [/^ddr\/[^/]+\/cmd\/reply$/, "cmdReply"],
  // carry-back and room switch (shared/topics.ts roomCmd, simCtrl, simCtrlReply)
  [/^ddr\/[^/]+\/room\/cmd$/, "roomCmd"],
  [/^ddr\/[^/]+\/sim\/ctrl$/, "simCtrl"],
  [/^ddr\/[^/]+\/sim\/ctrl\/reply$/, "simCtrlReply"],
  [/^ddr\/presence\/[^/]+$/, "presence"],
  [/^ddr\/[^/]+\/presence\/[^/]+$/, "presence"],
];

/** The per-robot topics, `ddr/{robot}/{kind}` (the robot may be `+`). */
const PER_ROBOT = new Set(["cmd", "move", "event", "state", "settings", "log", "scene", "sim"]);

export function topicFamily(filter: string): string {
  for (const [re, family] of FIXED) if (re.test(filter)) return family;
  const parts = filter.split("/");
  const kind = parts[2];
  if (parts.length === 3 && parts[0] === "ddr" && kind !== undefined && PER_ROBOT.has(kind)) return kind;
  return "other";
}

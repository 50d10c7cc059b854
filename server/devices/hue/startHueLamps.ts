import { randomBytes } from "node:crypto";
import type { HueLampStatus } from "../../../shared/messages.js";
import { topics } from "../../../shared/topics.js";
import type { Component, DevicesRoleDeps } from "../DevicesRole.js";
import { MockHueBridge } from "../hue-mock/MockHueBridge.js";
import { HueLampAdapter } from "./HueLampAdapter.js";
import { HueRestClient } from "./HueRestClient.js";

export interface HueLamps {
  /** what to stop, in start order (stop them in reverse) */
  components: Component[];
  /** the embedded mock Hue bridge's port, or null when HUE_BRIDGE_URL names a real bridge */
  hueMockPort: number | null;
}

/** Hue v1 limits are real-world time; the clock runs SIM_SPEED times faster, so convert to clock ms. */
const HUE_MIN_INTERVAL_MS = 100;
const HUE_TIMEOUT_MS = 3000;

/**
 * The devices role's lamp side: the Hue adapter of each lamp and, unless HUE_BRIDGE_URL names a real bridge,
 * the embedded mock bridge on HUE_MOCK_PORT with HUE_USERNAME (generated if unset) whitelisted. Nothing here
 * may keep the system from cleaning: a mock that cannot listen or a missing username leaves the lamp out,
 * reported on the lamp's status topic and in the log. Each part talks only MQTT or HTTP.
 */
export async function startHueLamps(deps: Omit<DevicesRoleDeps, "realTimeOfDayMs">): Promise<HueLamps> {
  const components: Component[] = [];
  try {
    return { components, hueMockPort: await startLamps(deps, components) };
  } catch (err) {
    for (const c of components.reverse()) await c.stop();
    throw err;
  }
}

/** Starts the mock and the lamps into `components`; returns the mock's port, or null. */
async function startLamps(
  deps: Omit<DevicesRoleDeps, "realTimeOfDayMs">,
  components: Component[],
): Promise<number | null> {
  const { config, bus, clock } = deps;
  const real = (ms: number) => ms * config.simSpeed;
  const log = deps.logger.child({ component: "hue" });
  const unusable = (error: string, data: Record<string, unknown>) => {
    log.error(data, error);
    const status: HueLampStatus = { reachable: false, on: null, error, ts: Math.round(clock.now()) };
    bus.send(topics.hueLampStatus(), status, { retain: true });
    return null;
  };
  let bridgeUrl = config.hueBridgeUrl;
  let username = config.hueUsername;
  let hueMockPort: number | null = null;
  if (!bridgeUrl) {
    username ??= randomBytes(20).toString("hex");
    const mock = new MockHueBridge({
      host: config.hueMockHost,
      port: config.hueMockPort,
      clock,
      linkWindowMs: real(30_000),
      whitelist: [username],
      logger: deps.logger.child({ component: "hue-mock" }),
    });
    try {
      hueMockPort = await mock.start();
    } catch (err) {
      const code = (err as NodeJS.ErrnoException).code ?? (err as Error).message;
      const where = `${config.hueMockHost}:${config.hueMockPort}`;
      return unusable(`the mock Hue bridge cannot listen on ${where} (${code}): set HUE_MOCK_PORT`, {});
    }
    components.push({ name: "hue-mock", stop: () => mock.stop() });
    const publishLights = () =>
      bus.send(topics.hueMockLights(), mock.snapshot(clock.now()), { retain: true });
    mock.model.onChange(publishLights);
    await bus.subscribe(topics.hueMockLinkButton(), () => mock.model.pressLinkButton());
    publishLights();
    bridgeUrl = mock.url;
  }
  if (!username)
    return unusable("HUE_USERNAME is not set: pair with `npm run hue:pair -- --bridge URL` and set it", {
      bridge: bridgeUrl,
    });
  // A fleet: HUE_LIGHTS gives robots lights of their own; without it the one lamp (HUE_LIGHT) follows the
  // default robot (ROBOT_ID), and the other robots' blinkers drive no lamp.
  const lights = config.hueLights
    ? Object.entries(config.hueLights).map(([robot, light]) => ({ robot, light, ownLamp: true }))
    : [{ robot: config.robotId, light: config.hueLight, ownLamp: false }];
  for (const { robot, light, ownLamp } of lights) {
    // one client per lamp: stopping a lamp aborts its client's requests, never another lamp's
    const client = new HueRestClient({ bridgeUrl, username, clock, timeoutMs: real(HUE_TIMEOUT_MS) });
    const lamp = new HueLampAdapter({
      bus,
      client,
      light,
      brightness: config.hueBrightness,
      clock,
      logger: ownLamp ? log.child({ robot }) : log,
      minIntervalMs: real(HUE_MIN_INTERVAL_MS),
      retryMs: real(250),
      maxRetryMs: real(5000),
      follows: { robot, defaultRobot: config.robotId },
      ownLamp,
    });
    const unprobe = deps.inFlight?.addProbe(() => client.pending);
    components.push({
      name: ownLamp ? `hue-${robot}` : "hue",
      stop: () => {
        lamp.stop();
        unprobe?.();
      },
    });
    await lamp.start();
  }
  return hueMockPort;
}

import { afterEach, describe, expect, it } from "vitest";
import { VirtualClock } from "../../shared/clock.js";
import { silentLogger } from "../../shared/logger.js";
import { MockHueBridge, REQUEST_LOG_SIZE } from "../../server/devices/hue-mock/MockHueBridge.js";

/**
 * A leak the soak found: the embedded mock Hue bridge (the product's lamp when no HUE_BRIDGE_URL is set)
 * logged every request for ever, two a second while the lamp blinks. It keeps the last REQUEST_LOG_SIZE.
 */
describe("MockHueBridge's request log", () => {
  let bridge: MockHueBridge | undefined;
  afterEach(async () => {
    await bridge?.stop();
    bridge = undefined;
  });

  it("keeps only the newest REQUEST_LOG_SIZE requests", async () => {
    bridge = new MockHueBridge({
      host: "127.0.0.1",
      port: 0,
      logger: silentLogger,
      clock: new VirtualClock(0),
    });
    await bridge.start();
    const total = REQUEST_LOG_SIZE + 25;
    for (let i = 0; i < total; i++) {
      const res = await fetch(`${bridge.url}/api/nobody/lights/${i}`);
      await res.arrayBuffer();
    }
    expect(bridge.requests).toHaveLength(REQUEST_LOG_SIZE);
    expect(bridge.requests[0]?.path).toBe(`/api/nobody/lights/25`);
    expect(bridge.requests.at(-1)?.path).toBe(`/api/nobody/lights/${total - 1}`);
  });
});

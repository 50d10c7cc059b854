import { once } from "node:events";
import mqttPacket from "mqtt-packet";
import { describe, expect, it } from "vitest";
import { WebSocket } from "ws";
import { startTestSystem, TEST_PASSWORD } from "../../helpers/testSystem.js";

/**
 * Stopping the system (Ctrl+C on `npm start`) while a dashboard is open: the browser's live view is an
 * MQTT session over a WebSocket upgraded from the console's HTTP server. The HTTP server does not close
 * upgraded sockets, and used to wait for this one until the browser's keep-alive gave up (about 80 s).
 */
describe("stopping with a browser connected", () => {
  it("cuts the browser's live MQTT session and stops", async () => {
    const t = await startTestSystem();
    const port = t.system.ports.http;
    expect((await t.api.login("admin", TEST_PASSWORD)).status).toBe(200);
    const ws = new WebSocket(`ws://127.0.0.1:${port}/mqtt`, "mqtt", {
      headers: { host: `127.0.0.1:${port}`, cookie: t.api.cookieHeader() },
    });
    try {
      await once(ws, "open");
      const connack = once(ws, "message");
      ws.send(
        mqttPacket.generate({
          cmd: "connect",
          protocolId: "MQTT",
          protocolVersion: 4,
          clean: true,
          clientId: "ddr-web-stop-test",
          // a long keep-alive: unfixed, stop would wait 1.5 × this, far past the test's timeout
          keepalive: 120,
        }),
      );
      const [answer] = (await connack) as [Buffer];
      expect(answer[0]).toBe(0x20); // CONNACK: the session is up, as a dashboard's is
      const closed = once(ws, "close");
      // without the fix this waits for the session's keep-alive, longer than the test's timeout
      await t.stop();
      await closed;
      expect(ws.readyState).toBe(WebSocket.CLOSED);
    } finally {
      ws.terminate();
    }
  });
});

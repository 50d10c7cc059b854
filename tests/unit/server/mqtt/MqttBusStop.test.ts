import net from "node:net";
import { afterEach, describe, expect, it } from "vitest";
import { silentLogger } from "../../../../shared/logger.js";
import { topics } from "../../../../shared/topics.js";
import { MqttBus } from "../../../../server/mqtt/MqttBus.js";

/**
 * A broker that accepts the connection (CONNACK) and then never acknowledges anything, so a QoS 1 publish
 * stays in flight; `drop()` ends every connection and stops listening, as a broker that dies does.
 */
async function silentBroker(): Promise<{ url: string; drop: () => Promise<void> }> {
  const sockets = new Set<net.Socket>();
  const server = net.createServer((socket) => {
    sockets.add(socket);
    socket.once("data", () => socket.write(Buffer.from([0x20, 0x02, 0x00, 0x00])));
    socket.on("error", () => {});
  });
  await new Promise<void>((resolve) => server.listen(0, "127.0.0.1", resolve));
  const { port } = server.address() as net.AddressInfo;
  return {
    url: `mqtt://127.0.0.1:${port}`,
    drop: async () => {
      for (const s of sockets) s.destroy();
      await new Promise<void>((resolve) => server.close(() => resolve()));
    },
  };
}

describe("MqttBus.stop", () => {
  let bus: MqttBus | null = null;
  afterEach(async () => {
    await bus?.stop();
    bus = null;
  });

  it("waits for an unacknowledged publish while the link is up, and ends once the broker is gone", async () => {
    const broker = await silentBroker();
    bus = new MqttBus({ url: broker.url, clientId: "stop-test", logger: silentLogger });
    await bus.start();
    const published = bus.publish(topics.log("ddr"), { ts: 0, level: "info", message: "never acked" });
    published.catch(() => {}); // it fails when the client ends with it still in flight
    let stopped = false;
    const stopping = bus.stop().then(() => (stopped = true));
    bus = null;
    await new Promise((resolve) => setImmediate(resolve));
    expect(stopped).toBe(false); // the broker is up: its ack may still come

    // Before: end() waited for that ack for ever, reconnecting every second, and the process never exited.
    await broker.drop();
    await stopping;
    expect(stopped).toBe(true);
  });
});

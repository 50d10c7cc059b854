import mqtt from "mqtt";
import { loadOrCreateSecrets } from "../../server/credentials.js";
import { topics } from "../../shared/topics.js";
import { expect, test } from "./fixtures.js";
import { logIn } from "./helpers.js";

// A system of its own: this test makes the broker announce the cleaner gone.
test.use({ systemLabel: "presence" });

test("the dashboard says the cleaner is offline when the broker delivers its last will", async ({
  page,
  system,
}) => {
  await logIn(page);
  await expect(page.locator("#presence")).toContainText("cleaner online");
  await expect(page.locator("#offline")).toBeHidden();

  // A connection of the cleaner's account whose will says the cleaner is gone, dropped without a goodbye:
  // the broker publishes the will, exactly as when a cleaner process dies. "cleaner online" above may be the
  // robot list's, so the will may come while the page's retained copies are still on their way (LiveLink
  // leaves out the older "online" then: tests/integration/liveLinkRetained.test.ts).
  const { services } = await loadOrCreateSecrets(system.config.dataDir);
  const offline = { component: "cleaner", online: false, at: 0 };
  const doomed = await mqtt.connectAsync(`mqtt://127.0.0.1:${system.ports.mqtt}`, {
    protocolVersion: 4,
    clientId: "e2e-doomed-cleaner",
    username: services.cleaner.username,
    password: services.cleaner.password,
    reconnectPeriod: 0,
    will: {
      topic: topics.presence("ddr", "cleaner"),
      payload: Buffer.from(JSON.stringify(offline)),
      qos: 1,
      retain: true,
    },
  });
  doomed.stream.destroy();

  const banner = page.locator("#offline");
  await expect(banner).toBeVisible();
  await expect(banner).toHaveText("cleaner offline: START and STOP get no answer");
  await expect(page.locator("#presence")).toContainText("cleaner offline");

  // the cleaner says it is back (as after a reconnect): the banner goes
  const back = await mqtt.connectAsync(`mqtt://127.0.0.1:${system.ports.mqtt}`, {
    protocolVersion: 4,
    clientId: "e2e-cleaner-back",
    username: services.cleaner.username,
    password: services.cleaner.password,
    reconnectPeriod: 0,
  });
  await back.publishAsync(
    topics.presence("ddr", "cleaner"),
    JSON.stringify({ component: "cleaner", online: true, at: 1 }),
    { qos: 1, retain: true },
  );
  await back.endAsync();
  await expect(banner).toBeHidden();
  await expect(page.locator("#presence")).toContainText("cleaner online");
});

import type { WebSocketRoute } from "@playwright/test";
import { expect, test } from "./fixtures.js";
import { logIn } from "./helpers.js";

test("logout ends the session: the login form comes back, also after a reload", async ({ page }) => {
  await logIn(page);
  await page.getByRole("button", { name: "Log out" }).click();
  await expect(page.locator("#login-form")).toBeVisible();
  await expect(page.locator("#dashboard")).toBeHidden();
  expect(await page.evaluate(() => "__ddr" in window), "the test hook goes with the dashboard").toBe(false);
  await page.reload();
  await expect(page.locator("#login-form")).toBeVisible();
  await expect(page.locator("#dashboard")).toBeHidden();
});

test("a dropped live link shows the banner until it is back", async ({ page }) => {
  // Sit between the page and the broker's WebSocket so the test can cut the link.
  const links: WebSocketRoute[] = [];
  await page.routeWebSocket(/\/mqtt$/, (ws) => {
    ws.connectToServer();
    links.push(ws);
  });
  await logIn(page);
  const banner = page.locator("#conn-banner");
  await expect.poll(() => links.length, { message: "WebSocket links opened" }).toBe(1);
  await expect(page.locator("#phase")).not.toHaveText("—");
  await expect(banner).toBeHidden();

  await links[0]?.close({ code: 1011, reason: "e2e: link cut" });
  await expect(banner).toBeVisible();
  await expect(banner).toHaveText(/connection lost, retrying/i);

  // mqtt.js reconnects by itself; the session is still valid, so the dashboard stays.
  await expect.poll(() => links.length, { message: "WebSocket links opened", timeout: 15_000 }).toBe(2);
  await expect(banner).toBeHidden();
  await expect(page.locator("#dashboard")).toBeVisible();
});

import type { Page, TestInfo } from "@playwright/test";
import { expect } from "./fixtures.js";
import { keepScreenshot, logIn, SIM_WAIT_MS } from "./helpers.js";

/**
 * The operator's whole round, as the issue tells it: log in → dashboard → START → the progress bar grows,
 * the event log fills, the lamp blinks → STOP → the history shows the run. console-flow.spec.ts runs it on a
 * desktop screen, console-flow-phone.spec.ts on a 360×640 phone, each on a system of its own (START needs
 * the robot on its start-point). Screenshots of the dashboard and the history are attached to the report.
 */

/** Record every value the lamp read-out takes from now on (the blink is faster than polling). */
async function recordLamp(page: Page): Promise<void> {
  await page.evaluate(() => {
    const lamp = document.querySelector("#lamp");
    if (!lamp) throw new Error("#lamp is missing");
    const seen: string[] = [];
    (window as unknown as { __lampSeen: string[] }).__lampSeen = seen;
    new MutationObserver(() => {
      const v = lamp.getAttribute("data-lamp") ?? "";
      if (seen[seen.length - 1] !== v) seen.push(v);
    }).observe(lamp, { attributes: true, attributeFilter: ["data-lamp"] });
  });
}

const lampSeen = (page: Page) =>
  page.evaluate(() => (window as unknown as { __lampSeen?: string[] }).__lampSeen ?? []);

const progress = (page: Page) =>
  page.locator("#progress-bar").evaluate((el) => (el as HTMLProgressElement).value);

export async function fullRound(page: Page, testInfo: TestInfo, prefix: string): Promise<void> {
  const violations: string[] = [];
  page.on("console", (msg) => {
    if (/Content Security Policy|Refused to/i.test(msg.text())) violations.push(msg.text());
  });
  await logIn(page);
  await expect(page.locator("#phase")).toHaveText("idle");
  await expect(page.locator("#progress")).toHaveText("0 %");
  await recordLamp(page);

  await page.getByRole("button", { name: "START" }).click();
  await expect(page.locator("#cmd-message")).toHaveText("START accepted");
  await expect(page.locator("#phase")).toHaveText("cleaning");
  // In the log exactly once, wherever: on the real clock a bump may be logged right after it (newest first).
  await expect(page.locator("#event-log li").filter({ hasText: /cleaning started by admin/ })).toHaveCount(1);
  // Read while the run is surely on: on a busy machine the real-clock run may end during the polls below.
  await expect(page.locator("#elapsed")).not.toHaveText("—");
  await expect(page.locator("#time-left")).toHaveText(/about|estimating/);

  // The bar grows: two readings, the second larger.
  await expect
    .poll(() => progress(page), { message: "progress after START", timeout: SIM_WAIT_MS })
    .toBeGreaterThan(0);
  const early = await progress(page);
  await expect
    .poll(() => progress(page), { message: "progress growing", timeout: SIM_WAIT_MS })
    .toBeGreaterThan(early + 0.05);

  // The lamp blinks: on, off and on again while cleaning.
  await expect
    .poll(async () => (await lampSeen(page)).join(","), { message: "lamp values seen", timeout: SIM_WAIT_MS })
    .toMatch(/on,off,on/);
  // The 2D map shows cleaned tiles.
  await expect(page.locator("#tile-map")).toHaveAttribute("aria-label", /[1-9]\d* tiles cleaned/);
  await keepScreenshot(testInfo, `${prefix}-dashboard-cleaning.png`, (path) =>
    page.screenshot({ path, fullPage: true }),
  );

  await page.getByRole("button", { name: "STOP" }).click();
  await expect(page.locator("#cmd-message")).toHaveText("STOP accepted");
  await expect(page.locator("#phase")).toHaveText("stopped");
  await expect(page.locator("#stop-reason")).toHaveText(/^Stopped: /);
  await expect(page.locator("#event-log")).toContainText("cleaning stopped");
  await expect(page.locator("#lamp")).toHaveText("off");
  const logLines = await page.locator("#event-log li").count();
  expect(logLines, "event log lines").toBeGreaterThanOrEqual(2);

  await page.getByRole("link", { name: "History" }).click();
  await expect(page).toHaveURL(/\/history$/);
  const row = page.locator("#history-rows tr").first();
  await expect(row).toHaveAttribute("data-outcome", "stopped");
  await expect(row).toContainText("admin");
  await expect(row.locator("td.num").first()).not.toHaveText("0 %");
  await expect(page.locator("#history-summary")).toContainText("1 run: 1 stopped");
  await expect(page.locator("#history-charts svg")).toHaveCount(2);
  await keepScreenshot(testInfo, `${prefix}-history.png`, (path) =>
    page.screenshot({ path, fullPage: true }),
  );

  // Back to the dashboard with the browser's Back button; the page reloads into the history too.
  await page.goBack();
  await expect(page.locator("#dashboard")).toBeVisible();
  await page.goto("/history");
  await expect(page.locator("#history-rows tr")).toHaveCount(1);
  expect(violations, "CSP violations").toEqual([]);
}

import { fullRound } from "./consoleFlow.js";
import { expect, test } from "./fixtures.js";

// A system of its own: START needs the robot on its start-point.
test.use({
  systemLabel: "flow-phone",
  viewport: { width: 360, height: 640 },
  deviceScaleFactor: 2,
  isMobile: true,
  hasTouch: true,
});

test("the same round on a 360×640 phone, without sideways scrolling", async ({ page }, testInfo) => {
  await fullRound(page, testInfo, "phone");
  // The page is as wide as the screen (the runs table scrolls inside its own box).
  for (const [path, ready] of [
    ["/", "#event-log li"],
    ["/history", "#history-rows tr"],
  ] as const) {
    await page.goto(path);
    await expect(page.locator(ready).first()).toBeVisible();
    const width = await page.evaluate(() => document.documentElement.scrollWidth);
    expect(width, `page width on ${path}`).toBeLessThanOrEqual(360);
  }
});

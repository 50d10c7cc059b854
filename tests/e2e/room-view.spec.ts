import type { Page } from "@playwright/test";
import { expect, test } from "./fixtures.js";
import {
  distance,
  drawnAndSimulated,
  drawnRobot,
  expectRoomDrawn,
  keepScreenshot,
  logIn,
  waitUntilStill,
} from "./helpers.js";

// A system of its own, so START finds the robot on its start-point.
test.use({ systemLabel: "room-view" });

test("the drawn robot follows the simulated one", async ({ page }) => {
  await logIn(page);
  await expectRoomDrawn(page);
  // At rest on the start-point: drawn where the (retained) snapshot says.
  await expect
    .poll(() => gapToSimulated(page), { message: "tiles between drawn and simulated at rest" })
    .toBeLessThan(0.3);

  const before = await drawnRobot(page);
  await page.locator("#start").click();
  await expect(page.locator("#cmd-message")).toHaveText("START accepted");
  await expect
    .poll(async () => distance(await drawnRobot(page), before), { message: "tiles moved", timeout: 20_000 })
    .toBeGreaterThan(1);

  // While it moves the view runs a little behind (it blends the last two snapshots); once it stops, the
  // drawn robot comes to rest where the simulated one is.
  await page.locator("#stop").click();
  await expect(page.locator("#phase")).toHaveText("stopped");
  await waitUntilStill(page);
  expect(await gapToSimulated(page), "tiles between drawn and simulated once settled").toBeLessThan(0.3);
});

/** Tiles between the drawn robot and the newest snapshot's, read at one instant. */
async function gapToSimulated(page: Page): Promise<number> {
  const { drawn, sim } = await drawnAndSimulated(page);
  expect(sim, "a snapshot has arrived").not.toBeNull();
  return sim ? distance(drawn, sim) : Number.POSITIVE_INFINITY;
}

test.describe("on a phone", () => {
  test.use({ viewport: { width: 360, height: 640 }, deviceScaleFactor: 2, isMobile: true, hasTouch: true });

  test("the dashboard fits a 360×640 screen with START in view and the room drawn", async ({
    page,
  }, testInfo) => {
    await logIn(page);
    await expect(page.locator("#start")).toBeInViewport();
    await expect(page.locator("#stop")).toBeInViewport();
    const canvas = await page.locator("#room canvas").boundingBox();
    expect(canvas, "the 3D view has a canvas").not.toBeNull();
    if (canvas) {
      expect(canvas.width).toBeGreaterThan(250);
      expect(canvas.width).toBeLessThanOrEqual(360);
      expect(canvas.height).toBeGreaterThan(200);
    }
    const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
    expect(overflow, "no sideways scrolling").toBeLessThanOrEqual(0);
    await page.locator("#room").scrollIntoViewIfNeeded();
    await expectRoomDrawn(page);
    await keepScreenshot(testInfo, "phone-dashboard.png", (path) =>
      page.screenshot({ path, fullPage: true }),
    );
  });
});

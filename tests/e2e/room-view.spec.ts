import type { Page } from "@playwright/test";
import { expect, test } from "./fixtures.js";
import {
  distance,
  drawnAndSimulated,
  drawnRobot,
  expectRoomDrawn,
  framesOverAnimationFrames,
  keepScreenshot,
  logIn,
  SIM_WAIT_MS,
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

  // At rest, nothing changes: no frames; the snapshots of a run make it draw again.
  await expect.poll(() => framesOverAnimationFrames(page, 12), { message: "frames drawn at rest" }).toBe(0);
  const framesAtRest = await page.evaluate(() => window.__ddr?.framesDrawn ?? 0);
  const before = await drawnRobot(page);
  await page.locator("#start").click();
  await expect(page.locator("#cmd-message")).toHaveText("START accepted");
  await expect
    .poll(async () => distance(await drawnRobot(page), before), {
      message: "tiles moved",
      timeout: SIM_WAIT_MS,
    })
    .toBeGreaterThan(1);
  expect(
    await page.evaluate(() => window.__ddr?.framesDrawn ?? 0),
    "frames drawn while moving",
  ).toBeGreaterThan(framesAtRest);

  // While it moves the view runs a little behind (it blends the last two snapshots); once it stops, the
  // drawn robot comes to rest where the simulated one is.
  await page.locator("#stop").click();
  await expect(page.locator("#phase")).toHaveText("stopped");
  await waitUntilStill(page);
  expect(await gapToSimulated(page), "tiles between drawn and simulated once settled").toBeLessThan(0.3);

  // Nothing moves any more: the view stops drawing (it used to draw at display rate forever).
  await expect
    .poll(() => framesOverAnimationFrames(page, 12), { message: "frames drawn over 12 animation frames" })
    .toBe(0);
  expect(await page.evaluate(() => window.__ddr?.drawing), "no frame scheduled").toBe(false);
});

test("the legend opens and closes; dragging, keys and Reset view move the camera and bring it back", async ({
  page,
}) => {
  await logIn(page);
  await expectRoomDrawn(page);
  const legendButton = page.getByRole("button", { name: "Legend" });
  const legend = page.getByRole("complementary", { name: "What the 3D room shows" });
  // A wide view opens the legend beside the drawing at first.
  await expect(legendButton).toHaveAttribute("aria-expanded", "true");
  await expect(legend).toBeVisible();
  await expect(legend).toContainText("sonar beam: sees robot");
  await expect(legend).toContainText("planned path");
  await expectBeside(page);
  await legendButton.click();
  await expect(legend).toBeHidden();
  await legendButton.click();
  await expect(legend).toBeVisible();

  await expect.poll(() => framesOverAnimationFrames(page, 6), { message: "idle before the drag" }).toBe(0);
  const home = await cameraPose(page);
  const canvas = await page.locator("#room canvas").boundingBox();
  if (!canvas) throw new Error("no canvas");
  await page.mouse.move(canvas.x + canvas.width / 2, canvas.y + canvas.height / 2);
  await page.mouse.down();
  // Up and to the right: tilts the camera off the straight-down view and turns it.
  await page.mouse.move(canvas.x + canvas.width / 2 + 120, canvas.y + canvas.height / 2 - 80, { steps: 6 });
  await page.mouse.up();
  await expect
    .poll(async () => moved(home, await cameraPose(page)), { message: "dragged" })
    .toBeGreaterThan(0.5);
  await page.getByRole("button", { name: "Reset view" }).click();
  await expect.poll(async () => moved(home, await cameraPose(page)), { message: "reset" }).toBeLessThan(1e-3);

  // The keyboard does it too: + zooms in, 0 goes back.
  await page.locator("#room").focus();
  await page.keyboard.press("+");
  await expect
    .poll(async () => moved(home, await cameraPose(page)), { message: "zoomed" })
    .toBeGreaterThan(0.5);
  await page.keyboard.press("0");
  await expect
    .poll(async () => moved(home, await cameraPose(page)), { message: "0 resets" })
    .toBeLessThan(1e-3);
});

type Pose = { position: number[]; target: number[] };

async function cameraPose(page: Page): Promise<Pose> {
  const pose = await page.evaluate(() => window.__ddr?.camera ?? null);
  if (!pose) throw new Error("no camera (is WebGL on?)");
  return pose;
}

/** The largest difference, world units, between two camera poses. */
function moved(a: Pose, b: Pose): number {
  const all = [...a.position, ...a.target];
  const other = [...b.position, ...b.target];
  return Math.max(...all.map((v, i) => Math.abs(v - (other[i] ?? Number.NaN))));
}

/** The open legend never covers the drawing: wide, it is beside it; narrow, under it. */
async function expectBeside(page: Page): Promise<void> {
  const canvas = await page.locator("#room canvas").boundingBox();
  const legend = await page.locator(".room3d-legend").boundingBox();
  if (!canvas || !legend) throw new Error("canvas or legend not laid out");
  const apart =
    legend.x >= canvas.x + canvas.width - 0.5 ||
    legend.y >= canvas.y + canvas.height - 0.5 ||
    legend.x + legend.width <= canvas.x + 0.5;
  expect(apart, `legend ${JSON.stringify(legend)} overlaps canvas ${JSON.stringify(canvas)}`).toBe(true);
}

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
    // On a phone the legend starts closed and opens under the drawing, which keeps its size.
    const legendButton = page.getByRole("button", { name: "Legend" });
    await expect(legendButton).toHaveAttribute("aria-expanded", "false");
    const before = await page.locator("#room canvas").boundingBox();
    await legendButton.tap();
    await expect(page.getByRole("complementary", { name: "What the 3D room shows" })).toBeVisible();
    await expectBeside(page);
    expect(await page.locator("#room canvas").boundingBox(), "the drawing keeps its size").toEqual(before);
    await keepScreenshot(testInfo, "phone-dashboard.png", (path) =>
      page.screenshot({ path, fullPage: true }),
    );

    // Scrolled away, the view renders nothing, not even after a resize (which clears its canvas); back on
    // screen it is drawn again.
    await page.evaluate(() => window.scrollTo(0, document.documentElement.scrollHeight));
    await expect(page.locator("#room canvas")).not.toBeInViewport();
    await page.setViewportSize({ width: 360, height: 600 });
    expect(await framesOverAnimationFrames(page, 12), "frames rendered off screen").toBe(0);
    const framesAway = await page.evaluate(() => window.__ddr?.framesDrawn ?? 0);
    await page.locator("#room").scrollIntoViewIfNeeded();
    await expect
      .poll(() => page.evaluate(() => window.__ddr?.framesDrawn ?? 0), { message: "drawn back on screen" })
      .toBeGreaterThan(framesAway);
    await expectRoomDrawn(page);
  });
});

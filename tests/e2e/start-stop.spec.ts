import { expect, test } from "./fixtures.js";
import {
  distance,
  drawnRobot,
  expectRoomDrawn,
  keepScreenshot,
  logIn,
  SIM_WAIT_MS,
  waitUntilStill,
} from "./helpers.js";

// A system of its own: START needs the robot on its start-point, which a previous run may have left.
test.use({ systemLabel: "start-stop" });

test("a wrong password is refused with an error on the page", async ({ page }) => {
  await page.goto("/");
  await expect(page.locator("#login-form")).toBeVisible();
  await page.getByLabel("Username").fill("admin");
  await page.getByLabel("Password").fill("not-the-password");
  await page.getByRole("button", { name: "Log in" }).click();
  const error = page.locator("#login-error");
  await expect(error).toBeVisible();
  await expect(error).toHaveAttribute("role", "alert");
  await expect(error).toContainText(/wrong username or password/i);
  await expect(page.locator("#dashboard")).toBeHidden();
});

test("START cleans and moves the robot, STOP halts it with reason user", async ({ page }, testInfo) => {
  await logIn(page);
  await expect(page.locator("#phase")).toHaveText("idle");

  await expectRoomDrawn(page);
  await keepScreenshot(testInfo, "room-idle.png", (path) =>
    page.locator("#room canvas").screenshot({ path }),
  );

  const before = await drawnRobot(page);
  await page.locator("#start").click();
  // On a refusal this shows the cleaner's sentence, which says why.
  await expect(page.locator("#cmd-message")).toHaveText("START accepted");
  await expect(page.locator("#phase")).toHaveText("cleaning");
  await expect
    .poll(async () => distance(await drawnRobot(page), before), {
      message: "tiles the drawn robot has moved since START",
      timeout: SIM_WAIT_MS,
    })
    .toBeGreaterThan(0.5);

  await page.locator("#stop").click();
  await expect(page.locator("#cmd-message")).toHaveText("STOP accepted");
  await expect(page.locator("#phase")).toHaveText("stopped");
  await expect(page.locator("#reason")).toHaveAttribute("data-reason", "user");
  await expect(page.locator("#reason")).not.toHaveText("—");

  // Stopped means stopped: once at rest, it stays put while the system runs on. The 3D room draws only
  // when something changes, so time passing is read from the clock's readings on the page, not from frames.
  const rest = await waitUntilStill(page);
  const clock = page.locator("#clock");
  for (let reading = 0; reading < 3; reading++) {
    const shown = await clock.textContent();
    await expect(clock).not.toHaveText(shown ?? "");
  }
  expect(distance(await drawnRobot(page), rest)).toBeLessThan(0.01);
  await expect(page.locator("#phase")).toHaveText("stopped");
  await keepScreenshot(testInfo, "room-stopped.png", (path) => page.screenshot({ path, fullPage: true }));
});

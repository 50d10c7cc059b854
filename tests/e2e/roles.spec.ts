import { expect, test } from "./fixtures.js";
import { logIn } from "./helpers.js";

// A system of its own: this changes the settings and the users.
test.use({ systemLabel: "roles" });

test("an admin changes a setting and adds an operator, who sees no admin controls", async ({ page }) => {
  await logIn(page);
  await page.getByRole("link", { name: "Settings" }).click();
  await expect(page).toHaveURL(/\/settings$/);

  const limit = page.getByLabel("Highest temperature (°C)");
  await expect(limit).toHaveValue("25");
  await limit.fill("24.5");
  await page.getByRole("button", { name: "Save settings" }).click();
  await expect(page.locator("#settings-message")).toHaveText(/^Saved\./);
  await page.reload();
  await expect(page.getByLabel("Highest temperature (°C)")).toHaveValue("24.5");

  // A bad value is explained on the page and not sent.
  await page.getByLabel("Lamp blink half-period (ms)").fill("5");
  await page.getByRole("button", { name: "Save settings" }).click();
  await expect(page.locator("#settings-message")).toHaveText(/Not saved: blinkMs: must be >= 100/);

  await page.getByLabel("New user's name").fill("olga");
  await page.getByLabel("Their password (8+ characters)").fill("olga-password-1");
  await page.getByRole("button", { name: "Add user" }).click();
  await expect(page.locator("#users-message")).toHaveText("Added olga (operator).");
  await expect(page.locator('#users-rows tr[data-user="olga"]')).toContainText("olga");

  await page.getByRole("button", { name: "Log out" }).click();
  await logIn(page, { username: "olga", password: "olga-password-1" });
  await expect(page.locator("#user-name")).toHaveText("olga (operator)");
  await expect(page.getByRole("button", { name: "START" })).toBeVisible();
  await expect(page.getByRole("link", { name: "Settings" })).toBeHidden();
  await expect(page.locator("#devices")).toBeHidden();
  await page.goto("/settings");
  await expect(page.locator("#dashboard")).toBeVisible();
  await expect(page).toHaveURL(/\/$/);
});

import { expect, test } from "./fixtures.js";
import { logIn } from "./helpers.js";

test("too hot: the thermometer turns red and START is disabled with the reason shown", async ({ page }) => {
  await logIn(page);
  const temperature = page.locator("#temperature");
  await expect(temperature).toHaveAttribute("data-ok", "true");

  await page.getByLabel("Thermometer (°C)").fill("30");
  await page.getByRole("button", { name: "Set temperature" }).click();
  await expect(page.locator("#devices-message")).toHaveText("Thermometer set to 30 °C.");
  await expect(temperature).toHaveAttribute("data-ok", "false");
  await expect(temperature).toContainText("30.0 °C");

  // START would be refused: it is disabled, and says why in words beside it
  await expect(page.locator("#start")).toBeDisabled();
  await expect(page.locator("#start-why")).toContainText(/START is not possible now:.*temperature 30\.0 °C/);
  await expect(page.locator("#phase")).not.toHaveText("cleaning");

  // Back to normal for whatever runs next on this system.
  await page.getByLabel("Thermometer (°C)").fill("21.5");
  await page.getByRole("button", { name: "Set temperature" }).click();
  await expect(temperature).toHaveAttribute("data-ok", "true");
});

test("the clock can be set from the page", async ({ page }) => {
  await logIn(page);
  await page.getByLabel("Clock (HH:MM)").fill("11:30");
  await page.getByRole("button", { name: "Set clock" }).click();
  await expect(page.locator("#devices-message")).toHaveText("Clock set to 11:30.");
  await expect(page.locator("#clock")).toContainText("11:3");
  await expect(page.locator("#clock")).toHaveAttribute("data-ok", "true");
});

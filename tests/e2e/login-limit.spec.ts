import { expect, test } from "./fixtures.js";

// A system of its own: after this, its login limiter refuses this browser's address for a while.
test.use({ systemLabel: "login-limit" });

test("too many wrong passwords: the page says when to retry and holds the button", async ({ page }) => {
  await page.goto("/");
  const error = page.locator("#login-error");
  const submit = page.getByRole("button", { name: "Log in" });
  await page.getByLabel("Username").fill("admin");
  for (let attempt = 1; attempt <= 5; attempt++) {
    await page.getByLabel("Password").fill(`wrong-${attempt}`);
    await submit.click();
    await expect(error).toHaveText("Wrong username or password.");
  }
  await page.getByLabel("Password").fill("wrong-6");
  await submit.click();
  await expect(error).toHaveText(/^Too many attempts, retry in \d+ s\.$/);
  await expect(submit).toBeDisabled();
  await expect(page.locator("#dashboard")).toBeHidden();
});

import type { Page } from "@playwright/test";
import { expect, FAST, test } from "./fixtures.js";
import { cleanToDone, keepScreenshot, logIn } from "./helpers.js";

// A small empty room of its own at SIM_SPEED 16, so two whole runs to done take seconds.
test.use({
  systemLabel: "dashboard-truth",
  systemConfig: { ...FAST, scene: "sim/scenes/empty-8x8.json" },
});

/** START as any other client would press it (Home Assistant, a script): the dashboard only watches. */
function startFromElsewhere(page: Page): Promise<{ status: number; body: unknown }> {
  return page.evaluate(async () => {
    const session = (await (await fetch("/api/session")).json()) as { csrfToken: string };
    const res = await fetch("/api/robots/ddr/start", {
      method: "POST",
      headers: { "X-CSRF-Token": session.csrfToken },
    });
    return { status: res.status, body: (await res.json()) as unknown };
  });
}

async function setTemperature(page: Page, value: string): Promise<void> {
  await page.getByLabel("Thermometer (°C)").fill(value);
  await page.getByRole("button", { name: "Set temperature" }).click();
  await expect(page.locator("#devices-message")).toHaveText(`Thermometer set to ${value} °C.`);
}

test("a refused START shows every reason beside the last outcome; carry back, START again, done again", async ({
  page,
  simTime,
}, testInfo) => {
  // generous for a loaded machine, where the paced clock slows the two runs down rather than break them
  test.setTimeout(180_000);
  await logIn(page);
  await expect(page.locator("#phase")).toHaveText("idle");
  await expect(page.locator("#start-why")).toBeHidden();
  await expect(page.locator("#stop")).toBeDisabled();
  await cleanToDone(page, simTime);
  const outcome = await page.locator("#reason").textContent();
  expect(outcome).toMatch(/the room is clean/);

  // On the end-point, and too hot: START is disabled and says both reasons where the eye is.
  await setTemperature(page, "40");
  const why = page.locator("#start-why");
  await expect(page.locator("#start")).toBeDisabled();
  await expect(why).toContainText("START is not possible now:");
  await expect(why).toContainText("the robot is not at the start point");
  await expect(why).toContainText("temperature 40.0 °C is above the 25.0 °C limit");

  // Pressed anyway from elsewhere: refused, every reason shown beside the last outcome, which stays.
  const refused = await startFromElsewhere(page);
  expect(refused.status).toBe(409);
  const refusal = page.locator("#refusal");
  await expect(refusal).toBeVisible();
  await expect(refusal).toContainText(/refused at .*, 2 reasons:/);
  await expect(refusal.locator("li")).toHaveText([
    /^the robot is not at the start point/,
    "temperature 40.0 °C is above the 25.0 °C limit",
  ]);
  await expect(page.locator("#phase")).toHaveText("done");
  await expect(page.locator("#reason")).toHaveText(outcome ?? "");
  await page.evaluate(() => window.scrollTo(0, 0));
  await keepScreenshot(testInfo, "dashboard-refused.png", (path) => page.screenshot({ path }));

  // Cool again and carry the robot back: idle on the start point, the refusal gone, START possible.
  await setTemperature(page, "21.5");
  await expect(why).not.toContainText("temperature");
  await page.getByRole("button", { name: "Carry the robot back" }).click();
  await expect(page.locator("#cmd-message")).toHaveText("Carried back: the robot is on its start point.");
  await expect(page.locator("#phase")).toHaveText("idle");
  await expect(page.locator("#refusal-row")).toBeHidden();
  await expect(why).toBeHidden();
  await cleanToDone(page, simTime);

  const history = await page.evaluate(async () => (await (await fetch("/api/history")).json()) as unknown);
  const runs = (history as { runs: Array<{ outcome: string }> }).runs;
  expect(runs.map((r) => r.outcome)).toEqual(["done", "done"]);
});

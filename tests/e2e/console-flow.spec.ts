import { fullRound } from "./consoleFlow.js";
import { test } from "./fixtures.js";

// A system of its own: START needs the robot on its start-point.
test.use({ systemLabel: "flow-desktop", viewport: { width: 1280, height: 900 } });

test("log in, START, watch it clean, STOP, find the run in the history", async ({ page }, testInfo) => {
  await fullRound(page, testInfo, "desktop");
});

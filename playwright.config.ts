import { defineConfig } from "@playwright/test";

/**
 * Browser tests (tests/e2e). Each worker boots the whole system in-process on random ports with its own
 * folders, one per spec file's label (see tests/e2e/fixtures.ts), so nothing needs to be running first and
 * two workers never share anything; `npm run test:e2e` builds the client, which the console serves, then
 * runs these. Chromium is the system's (`apt-get install -y chromium`), never a
 * downloaded one: tests/e2e/global-setup.ts fails loudly when it is missing.
 */
const CHROMIUM_PATH = process.env.CHROMIUM_PATH ?? "/usr/bin/chromium";

export default defineConfig({
  testDir: "tests/e2e",
  testMatch: "**/*.spec.ts",
  globalSetup: "./tests/e2e/global-setup.ts",
  outputDir: "test-results",
  // generous: on a busy machine the paced clock slows a run down rather than break it (tests/e2e/helpers.ts)
  timeout: 180_000,
  expect: { timeout: 15_000 },
  fullyParallel: false,
  forbidOnly: !!process.env.CI,
  // Two: much of a spec's time is a page or a run waited for, which the other worker's spec fills.
  workers: 2,
  retries: 0,
  reporter: [["list"], ["html", { open: "never", outputFolder: "playwright-report" }]],
  use: {
    headless: true,
    screenshot: "only-on-failure",
    trace: "retain-on-failure",
    video: "off",
    launchOptions: {
      executablePath: CHROMIUM_PATH,
      args: [
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        "--no-first-run",
        "--no-sandbox",
        // No GPU here: WebGL (the 3D room) runs on SwiftShader. Chromium deprecated falling back to it
        // silently; this opts in explicitly, which is fine for our own trusted test pages.
        "--enable-unsafe-swiftshader",
      ],
    },
  },
});

import type { Page, TestInfo } from "@playwright/test";
import { ADMIN, expect } from "./fixtures.js";
import type { PacedTimeDriver } from "./PacedTimeDriver.js";

export interface Point {
  x: number;
  y: number;
}

export interface CanvasStats {
  width: number;
  height: number;
  /** colours seen, each channel quantised to 16 levels */
  distinct: number;
  /** share of the sampled pixels that have the most common colour, 0..1 */
  dominantShare: number;
}

/**
 * How long a test waits for the sim to get somewhere (the robot moved, the bar grew, the run is done). The
 * paced clock (PacedTimeDriver) slows the world down on a busy machine instead of breaking the run, so this
 * only bounds a run that is broken; it costs nothing when the run is fine.
 */
export const SIM_WAIT_MS = 90_000;

/** Open the page and log in through the form, as a person would. */
export async function logIn(page: Page, user: { username: string; password: string } = ADMIN): Promise<void> {
  await page.goto("/");
  await page.getByLabel("Username").fill(user.username);
  await page.getByLabel("Password").fill(user.password);
  await page.getByRole("button", { name: "Log in" }).click();
  await expect(page.locator("#dashboard")).toBeVisible();
}

/** Read the 3D view's pixels (the renderer keeps its drawing buffer for this) and summarise them. */
export function canvasStats(page: Page): Promise<CanvasStats> {
  return page.evaluate(() => {
    const canvas = document.querySelector<HTMLCanvasElement>("#room canvas");
    if (!canvas || canvas.width === 0 || canvas.height === 0)
      return { width: 0, height: 0, distinct: 0, dominantShare: 1 };
    const copy = document.createElement("canvas");
    copy.width = canvas.width;
    copy.height = canvas.height;
    const ctx = copy.getContext("2d");
    if (!ctx) throw new Error("no 2D context to read the canvas with");
    ctx.drawImage(canvas, 0, 0);
    const data = ctx.getImageData(0, 0, copy.width, copy.height).data;
    const counts = new Map<number, number>();
    let sampled = 0;
    for (let i = 0; i < data.length; i += 4 * 7) {
      const key = (((data[i] ?? 0) >> 4) << 8) | (((data[i + 1] ?? 0) >> 4) << 4) | ((data[i + 2] ?? 0) >> 4);
      counts.set(key, (counts.get(key) ?? 0) + 1);
      sampled++;
    }
    const top = Math.max(...counts.values());
    return {
      width: canvas.width,
      height: canvas.height,
      distinct: counts.size,
      dominantShare: top / sampled,
    };
  });
}

/** Expect the 3D room to be drawn: many colours, none covering nearly everything. */
export async function expectRoomDrawn(page: Page): Promise<void> {
  await expect
    .poll(async () => (await canvasStats(page)).distinct, { message: "colours in the 3D view" })
    .toBeGreaterThan(8);
  const stats = await canvasStats(page);
  expect(stats.dominantShare, "share of the most common colour").toBeLessThan(0.9);
}

/** Where the page draws the robot (window.__ddr test hook), in tile units. */
export function drawnRobot(page: Page): Promise<Point> {
  return page.evaluate(() => {
    if (!window.__ddr) throw new Error("window.__ddr is not installed (is the dashboard open?)");
    return window.__ddr.robot;
  });
}

/** The drawn robot and the newest simulated one, read at the same instant. */
export function drawnAndSimulated(page: Page): Promise<{ drawn: Point; sim: Point | null }> {
  return page.evaluate(() => {
    if (!window.__ddr) throw new Error("window.__ddr is not installed (is the dashboard open?)");
    const s = window.__ddr.lastSnapshot;
    return { drawn: window.__ddr.robot, sim: s ? { x: s.robot.x, y: s.robot.y } : null };
  });
}

/**
 * 3D frames the page renders while it shows `count` animation frames (events, not a timer): the
 * dashboard's view, or the replay page's runs (window.__ddr test hook).
 */
export function framesOverAnimationFrames(
  page: Page,
  count: number,
  view: "dashboard" | "replay" = "dashboard",
): Promise<number> {
  return page.evaluate(
    async ({ n, replay }) => {
      const drawn = () => {
        if (!window.__ddr) throw new Error("window.__ddr is not installed (is anyone logged in?)");
        return replay ? window.__ddr.replay.framesDrawn : window.__ddr.framesDrawn;
      };
      const before = drawn();
      for (let k = 0; k < n; k++) await new Promise((r) => requestAnimationFrame(r));
      return drawn() - before;
    },
    { n: count, replay: view === "replay" },
  );
}

export function distance(a: Point, b: Point): number {
  return Math.hypot(a.x - b.x, a.y - b.y);
}

/** The system clock readings over which a still robot must not move (waitUntilStill), and the most it waits. */
const QUIET_READINGS = 2;
const MAX_READINGS = 40;

/**
 * Wait until the drawn robot has stayed where it is over QUIET_READINGS of the system's clock readings shown
 * on the page (#clock) and the view draws no more frames; returns where it rests. Quiet is counted in the
 * system's own time, never the test machine's (no sleeps, no Date.now): a machine too busy to deliver a
 * snapshot for a while slows the system's clock too (PacedTimeDriver), so it cannot pass for a robot at rest.
 */
export async function waitUntilStill(page: Page): Promise<Point> {
  const clock = page.locator("#clock");
  let rest = await drawnRobot(page);
  for (let readings = 0, quiet = 0; quiet < QUIET_READINGS; readings++) {
    if (readings >= MAX_READINGS)
      throw new Error(`the drawn robot kept moving over ${MAX_READINGS} of the system's clock readings`);
    const shown = (await clock.textContent()) ?? "";
    await expect(clock, "the system's clock readings go on").not.toHaveText(shown, { timeout: SIM_WAIT_MS });
    const now = await drawnRobot(page);
    quiet = distance(now, rest) > 0.001 ? 0 : quiet + 1;
    rest = now;
  }
  await expect.poll(() => framesOverAnimationFrames(page, 12), { message: "frames drawn at rest" }).toBe(0);
  return drawnRobot(page);
}

/** Save a screenshot in this test's folder under test-results/ and attach it to the report. */
export async function keepScreenshot(
  testInfo: TestInfo,
  name: string,
  shoot: (path: string) => Promise<unknown>,
): Promise<void> {
  const path = testInfo.outputPath(name);
  await shoot(path);
  await testInfo.attach(name, { path, contentType: "image/png" });
}

/**
 * Press START on the dashboard and watch the run to done: accepted, cleaning with the lamp blinking and STOP
 * offered, then done with the banner gone and nothing left to stop. The run's time is held while the page is
 * read at its start, so a high SIM_SPEED cannot end it before a slow page has shown it running.
 */
export async function cleanToDone(page: Page, time: PacedTimeDriver): Promise<void> {
  await expect(page.locator("#start")).toBeEnabled();
  await time.whileHeld(async () => {
    await page.locator("#start").click();
    await expect(page.locator("#cmd-message")).toHaveText("START accepted");
    await expect(page.locator("#phase")).toHaveText("cleaning");
    await expect(page.locator("#lamp")).toHaveText("blinking");
    await expect(page.locator("#stop")).toBeEnabled();
  });
  await expect(page.locator("#phase")).toHaveText("done", { timeout: SIM_WAIT_MS });
  // the banner spoke of a run that is over now
  await expect(page.locator("#cmd-message")).toBeHidden();
  await expect(page.locator("#stop")).toBeDisabled();
}

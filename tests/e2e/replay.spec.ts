import fs from "node:fs/promises";
import type { Page } from "@playwright/test";
import type { HistoryReply } from "../../shared/api.js";
import { RunFileSchema, type RunFile } from "../../shared/runFile.js";
import { replayRun } from "../../sim/RunReplayer.js";
import { ADMIN, bootE2eSystem, expect, FAST, test } from "./fixtures.js";
import { framesOverAnimationFrames, SIM_WAIT_MS } from "./helpers.js";

/**
 * Replay in the browser (issue 12), on one system of its own (an 8×8 room, the sim 16× faster than real time):
 * a run to done, then History → Replay, seek to the middle and play to the end; compare strategies opens two
 * views that both finish; export, then import on a second system with a fresh data dir, replays the same.
 */
test.describe.configure({ mode: "serial" });

test.use({ systemLabel: "replay", systemConfig: { ...FAST, scene: "sim/scenes/empty-8x8.json" } });

async function logIn(page: Page, url: string): Promise<void> {
  await page.goto(url);
  await page.getByLabel("Username").fill(ADMIN.username);
  await page.getByLabel("Password").fill(ADMIN.password);
  await page.getByRole("button", { name: "Log in" }).click();
  await expect(page.locator("#nav")).toBeVisible();
}

/** Seek the player to play time `ms` by setting the range as a drag would. */
async function seekTo(page: Page, ms: number): Promise<void> {
  await page.locator("#replay-seek").fill(String(ms));
  await expect(page.locator("#replay-content")).toHaveAttribute("data-t", String(ms));
}

function replayFrames(page: Page): Promise<number> {
  return page.evaluate(() => window.__ddr?.replay.framesDrawn ?? Number.NaN);
}

/** A paused player with nothing changing draws no frames and has none scheduled. */
async function expectIdle(page: Page, when: string): Promise<void> {
  await expect
    .poll(() => framesOverAnimationFrames(page, 12, "replay"), { message: `3D frames drawn ${when}` })
    .toBe(0);
  expect(await page.evaluate(() => window.__ddr?.replay.drawing), `a frame scheduled ${when}`).toBe(false);
}

async function paneFigures(page: Page, index = 0) {
  const pane = page.locator(".replay-pane").nth(index);
  return {
    x: Number(await pane.getAttribute("data-x")),
    y: Number(await pane.getAttribute("data-y")),
    moves: Number(await pane.locator('[data-figure="moves"]').textContent()),
    bumps: Number(await pane.locator('[data-figure="bumps"]').textContent()),
  };
}

/** The world's pose at sim time t, by re-simulating the file here (not the browser's code path). */
function poseAt(file: RunFile, t: number): { x: number; y: number } {
  let at = { x: Number.NaN, y: Number.NaN };
  replayRun(file, (entry, world) => {
    if (world.time() <= t) at = { x: world.pose().x, y: world.pose().y };
  });
  return at;
}

/** Tiles the cleaner believed cleaned at sim time t, from the recording's `cleaner` entries. */
function cleanedAt(file: RunFile, t: number): number {
  const map = new Map<string, string>();
  for (const e of file.timeline)
    if (e.type === "cleaner" && e.t <= t) for (const [r, c, s] of e.cells) map.set(`${r},${c}`, s);
  return [...map.values()].filter((s) => s === "1").length;
}

let first: { mid: number; x: number; y: number; file: string } | null = null;

test("a run to done, then History → Replay: seek to the middle shows that moment, play runs to the end", async ({
  page,
  system,
  simTime,
}, testInfo) => {
  test.setTimeout(180_000);
  await logIn(page, system.url);
  // held until the page has shown the answer, which goes once the run is over (seconds at SIM_SPEED 16)
  await simTime.whileHeld(async () => {
    await page.locator("#start").click();
    await expect(page.locator("#cmd-message")).toHaveText("START accepted");
  });
  await expect(page.locator("#phase")).toHaveText("done", { timeout: SIM_WAIT_MS });

  await page.getByRole("link", { name: "History" }).click();
  const row = page.locator("#history-rows tr").first();
  await expect(row.locator(".replay-run")).toBeVisible();
  const runId = Number(await row.getAttribute("data-run"));
  const history = (await (await page.request.get(`${system.url}/api/history`)).json()) as HistoryReply;
  const record = history.runs.find((r) => r.id === runId);
  const text = await (await page.request.get(`${system.url}/api/history/${runId}/recording`)).text();
  const file = RunFileSchema.parse(JSON.parse(text));

  await row.locator(".replay-run").click();
  await expect(page).toHaveURL(new RegExp(`/replay\\?runs=${runId}$`));
  await expect(page.locator(".replay-kind")).toHaveText("re-simulated and checked against the recording");
  await expect(page.locator(".replay-divergence")).toHaveCount(0);
  const duration = Number(await page.locator("#replay-seek").getAttribute("max"));
  expect(duration).toBe(Math.round(file.result.endT - file.result.startT));

  await expectIdle(page, "paused at the start");
  const framesBefore = await replayFrames(page);
  const mid = Math.round(duration / 2 / 100) * 100;
  await seekTo(page, mid);
  await expect
    .poll(() => replayFrames(page), { message: "a seek draws the room" })
    .toBeGreaterThan(framesBefore);
  await expectIdle(page, "paused after the seek");
  const shown = await paneFigures(page);
  // where the live run had the robot at that sim time, and what the cleaner had cleaned by then
  const truth = poseAt(file, file.result.startT + mid);
  expect(Math.hypot(shown.x - truth.x, shown.y - truth.y), "tiles from the recorded pose").toBeLessThan(0.25);
  const cleaned = cleanedAt(file, file.result.startT + mid);
  expect(cleaned).toBeGreaterThan(0);
  expect(cleaned).toBeLessThan(64);
  await expect(page.locator(".replay-map")).toHaveAttribute(
    "aria-label",
    new RegExp(`: ${cleaned} tiles cleaned`),
  );
  expect(shown.moves).toBeGreaterThan(0);
  expect(shown.moves).toBeLessThan(file.result.moves.total);
  await testInfo.attach("player-1280.png", { body: await page.screenshot(), contentType: "image/png" });

  // the keyboard: ↑ to a faster speed, space to play; it plays to the end and stops there
  await page.locator("#replay-title").focus();
  for (let i = 0; i < 6; i++) await page.keyboard.press("ArrowUp");
  await expect(page.locator("#replay-speed")).toHaveValue("50");
  await page.keyboard.press(" ");
  await expect(page.locator(".replay-pane")).toHaveAttribute("data-finished", "true", { timeout: 30_000 });
  await expect(page.locator("#replay-content")).toHaveAttribute("data-playing", "false");
  await expectIdle(page, "at the end");
  const end = await paneFigures(page);
  expect(end.moves).toBe(record?.moves);
  expect(end.bumps).toBe(record?.bumps);
  expect(Math.hypot(end.x - file.result.finalPose.x, end.y - file.result.finalPose.y)).toBeLessThan(1e-3);
  await expect(page.locator(".replay-status")).toHaveText(/^Finished \(done\) at /);
  await expect(page.locator(".replay-map")).toHaveAttribute("aria-label", /: 64 tiles cleaned/);
  // ← goes back to the last event before the end
  await page.keyboard.press("ArrowLeft");
  // (the playhead is shown at the next frame the key asks for, not at once)
  await expect
    .poll(async () => Number(await page.locator("#replay-content").getAttribute("data-t")))
    .toBeLessThan(duration);
  first = { mid, x: shown.x, y: shown.y, file: text };
});

test("compare strategies opens two views side by side; both finish with their figures", async ({
  page,
  system,
}, testInfo) => {
  test.setTimeout(240_000);
  await logIn(page, `${system.url}/history`);
  await expect(page.locator("#compare-room")).toHaveValue("empty-8x8");
  await page.locator("#compare-strategies").click();
  await expect(page).toHaveURL(/\/replay\?runs=\d+,\d+$/);
  // the panes, or the page's reason why not; either way a failure says what the page and the history show
  const panesOrReason = page.locator(".replay-pane, #replay-message:not(:empty)").first();
  const timedOut = await expect(panesOrReason)
    .toBeVisible({ timeout: 200_000 })
    .then(() => null)
    .catch((err: unknown) => err as Error);
  const refused = await page.locator("#replay-message").textContent();
  if (timedOut || refused) {
    const rows = (await (
      await page.request.get(`${system.url}/api/history?limit=10`)
    ).json()) as HistoryReply;
    const says = refused || (await page.locator("#replay-content").textContent());
    throw new Error(`the player says "${says}"; history: ${JSON.stringify(rows.runs)}`, { cause: timedOut });
  }
  await expect(page.locator(".replay-pane")).toHaveCount(2);
  await expect(page.locator(".replay-pane h3").nth(0)).toContainText("seed strategy in empty-8x8");
  await expect(page.locator(".replay-pane h3").nth(1)).toContainText("default strategy in empty-8x8");
  await expect(page.locator("#replay-verdict")).toContainText(/finished first|same time/);
  const mid = Math.round(Number(await page.locator("#replay-seek").getAttribute("max")) / 2 / 100) * 100;
  await seekTo(page, mid);
  // both at the same time since their START
  for (const i of [0, 1])
    await expect(page.locator('.replay-pane [data-figure="time"]').nth(i)).toHaveText(
      (await page.locator("#replay-time").textContent())?.split(" / ")[0] ?? "?",
    );
  await keepShot(page, testInfo, "side-by-side-1280.png");
  await page.locator("#replay-speed").selectOption("50");
  await page.locator("#replay-play").click();
  for (const i of [0, 1]) {
    const pane = page.locator(".replay-pane").nth(i);
    await expect(pane).toHaveAttribute("data-finished", "true", { timeout: 30_000 });
    await expect(pane.locator(".replay-status")).toHaveText(/^Finished \(done\) at \d+:\d\d\.\d$/);
    expect(Number(await pane.locator('[data-figure="moves"]').textContent())).toBeGreaterThan(20);
    await expect(pane.locator('[data-figure="progress"]')).toHaveText("100 %");
  }
  await page.setViewportSize({ width: 360, height: 640 });
  await keepShot(page, testInfo, "side-by-side-360.png");
});

test("export, then import on a fresh data dir: the run replays the same there", async ({ page, system }) => {
  const exported = first;
  // serial: a failed first test skips this one; run alone (-g), it fails instead of passing silently
  if (!exported) throw new Error("needs the first test's run: run the whole file");
  await logIn(page, `${system.url}/history`);
  const row = page.locator('#history-rows tr[data-outcome="done"]').last();
  const [download] = await Promise.all([page.waitForEvent("download"), row.locator(".download-run").click()]);
  const saved = testInfo().outputPath("exported-run.json");
  await download.saveAs(saved);
  expect(await fs.readFile(saved, "utf8")).toBe(exported.file);

  const other = await bootE2eSystem("replay-import", { scene: "sim/scenes/empty-8x8.json" });
  try {
    await logIn(page, `${other.system.url}/history`);
    await page.locator("#import-run").setInputFiles(saved);
    await expect(page.locator("#history-tool-message")).toHaveText("exported-run.json imported as run 1.");
    const imported = page.locator('#history-rows tr[data-run="1"]');
    await expect(imported.locator(".outcome")).toHaveText("done");
    await imported.locator(".replay-run").click();
    await expect(page.locator(".replay-kind")).toHaveText("re-simulated and checked against the recording");
    await seekTo(page, exported.mid);
    const shown = await paneFigures(page);
    expect(shown.x).toBe(exported.x);
    expect(shown.y).toBe(exported.y);
  } finally {
    // the page first: a browser still connected to its live view holds a system's stop for over a minute
    await page.close();
    await other.stop();
  }
});

function testInfo() {
  return test.info();
}

async function keepShot(page: Page, info: ReturnType<typeof test.info>, name: string): Promise<void> {
  await info.attach(name, { body: await page.screenshot(), contentType: "image/png" });
}

/**
 * The browser's cost of the live 3D room (issue 12, "rendering on a budget"): `npm run bench:client`.
 *
 * For a 10×10 room (sim/scenes/furnished-10x10.json) and a generated 40×40 one, at SIM_SPEED 1 and 10, it
 * boots the whole system in this process (random ports, fresh data), opens the dashboard in the system's
 * Chromium (1280×800, WebGL on SwiftShader: there is no GPU here) and measures two windows:
 *   idle    logged in, the robot at rest on its start-point, nothing changing;
 *   active  a run playing (START pressed, the robot moving).
 * For each: main-thread busy time per second of the page (CDP Performance.getMetrics TaskDuration), the 3D
 * frames drawn per second (window.__ddr.framesDrawn), and per drawn frame the main thread's work in it
 * (every requestAnimationFrame callback of that frame, summed) and the time to the next frame while the
 * view keeps animating (the frame interval the user sees).
 *
 * Targets (exit 1 on a miss): idle: 0 frames drawn and main thread ≤ 5 % of a core; active at 10×: frame
 * work p95 ≤ 20 ms and frame interval p95 ≤ 50 ms (SwiftShader draws on the CPU, so the interval carries
 * the GPU process's work too, which a real GPU takes off the CPU). Figures go in the README, Performance.
 *
 *   npm run bench:client -- [idle seconds, default 5] [active seconds, default 8]
 */
import { mkdir, mkdtemp, rm, writeFile } from "node:fs/promises";
import os from "node:os";
import path from "node:path";
import { chromium, type Browser, type CDPSession, type Page } from "@playwright/test";
import playwrightConfig from "../../playwright.config.js";
import { parseScene } from "../../shared/scene.js";
import { startSystem, type System } from "../../server/system.js";
import { CHEAP_SCRYPT } from "../helpers/cheapScrypt.js";
import { seededRandom } from "../helpers/seededRandom.js";

const PASSWORD = "bench-password-1";
// The browser tests' Chromium and flags (system Chromium, SwiftShader WebGL), so the bench measures the same.
const LAUNCH = playwrightConfig.use?.launchOptions ?? {};
const IDLE_S = Number(process.argv[2] ?? 5);
const ACTIVE_S = Number(process.argv[3] ?? 8);

const TARGET = {
  idleFramesPerS: 0,
  idleMainThreadPct: 5,
  activeFrameWorkP95Ms: 20,
  activeFrameIntervalP95Ms: 50,
};

interface Window {
  label: string;
  seconds: number;
  mainThreadPct: number;
  framesPerS: number;
  /** ms of main-thread work per drawn frame */
  work: number[];
  /** ms from a drawn frame to the next while the view keeps animating */
  intervals: number[];
}

/** A 40×40 room with furniture about one box per 30 tiles, seeded so every run judges the same room. */
function room40(): unknown {
  const rnd = seededRandom(40);
  const statics: Array<{ name: string; x: number; y: number; w: number; h: number }> = [];
  for (let k = 0; statics.length < 50 && k < 500; k++) {
    const w = 1 + Math.floor(rnd() * 3);
    const h = 1 + Math.floor(rnd() * 3);
    const x = 2 + Math.floor(rnd() * (36 - w));
    const y = 2 + Math.floor(rnd() * (36 - h));
    const clash = statics.some(
      (o) => x < o.x + o.w + 1 && o.x < x + w + 1 && y < o.y + o.h + 1 && o.y < y + h + 1,
    );
    if (!clash) statics.push({ name: `box-${statics.length}`, x, y, w, h });
  }
  return parseScene({
    name: "bench-40x40",
    room: { cols: 40, rows: 40, tileSize: 0.3 },
    robot: { col: 0, row: 0, facing: "s" },
    staticObstacles: statics,
    movingObstacles: [],
  });
}

/**
 * Runs before the page's own scripts: wraps requestAnimationFrame so every callback's frame time and
 * duration are logged with the 3D view's frame count and whether it asked for another frame.
 */
function instrumentFrames(): void {
  const raf = window.requestAnimationFrame.bind(window);
  const log: Array<[number, number, number, boolean]> = [];
  Object.defineProperty(window, "__benchFrames", { value: log });
  window.requestAnimationFrame = (callback) =>
    raf((ts) => {
      const t0 = performance.now();
      callback(ts);
      const hook = (window as { __ddr?: { framesDrawn: number; drawing: boolean } }).__ddr;
      log.push([ts, performance.now() - t0, hook?.framesDrawn ?? -1, hook?.drawing ?? false]);
    });
}

/** The whole system on random ports and the real clock, its data in `root`. */
async function boot(root: string, scene: string, simSpeed: number): Promise<System> {
  const [dataDir, mapsDir] = [path.join(root, "data"), path.join(root, "maps")];
  for (const dir of [dataDir, mapsDir]) await mkdir(dir, { recursive: true });
  const ports = { port: 0, mqttPort: 0, simPort: 0, hueMockPort: 0 };
  const config = { ...ports, host: "127.0.0.1", dataDir, mapsDir, scene, simSpeed, clockStart: "10:00" };
  return startSystem(
    { ...config, adminPassword: PASSWORD, logLevel: "silent" },
    { passwordCost: CHEAP_SCRYPT },
  );
}

/** Seconds the page's main thread has been busy since it opened. */
async function taskSeconds(cdp: CDPSession): Promise<number> {
  const { metrics } = await cdp.send("Performance.getMetrics");
  return metrics.find((m) => m.name === "TaskDuration")?.value ?? Number.NaN;
}

/** Measure one window of `seconds` on the page as it is. */
async function measure(page: Page, cdp: CDPSession, label: string, seconds: number): Promise<Window> {
  const start = await page.evaluate(() => ({
    log: (window as unknown as { __benchFrames: unknown[] }).__benchFrames.length,
    frames: window.__ddr?.framesDrawn ?? 0,
    at: performance.now(),
  }));
  const task0 = await taskSeconds(cdp);
  await page.waitForTimeout(seconds * 1000);
  const task1 = await taskSeconds(cdp);
  const end = await page.evaluate(
    (from) => ({
      log: (
        window as unknown as { __benchFrames: Array<[number, number, number, boolean]> }
      ).__benchFrames.slice(from),
      frames: window.__ddr?.framesDrawn ?? 0,
      at: performance.now(),
    }),
    start.log,
  );
  const wall = (end.at - start.at) / 1000;
  // One entry per callback: gather them by frame; a frame counts when the 3D view drew in it.
  const byFrame = new Map<number, { work: number; drawnAfter: number; drawing: boolean }>();
  for (const [ts, ms, drawn, drawing] of end.log) {
    const f = byFrame.get(ts) ?? { work: 0, drawnAfter: -1, drawing: false };
    f.work += ms;
    f.drawnAfter = Math.max(f.drawnAfter, drawn);
    f.drawing = drawing;
    byFrame.set(ts, f);
  }
  const work: number[] = [];
  const intervals: number[] = [];
  let lastDrawn = start.frames;
  let previous: { ts: number; drawing: boolean } | null = null;
  for (const [ts, f] of [...byFrame.entries()].sort((a, b) => a[0] - b[0])) {
    if (f.drawnAfter <= lastDrawn) continue;
    lastDrawn = f.drawnAfter;
    work.push(f.work);
    if (previous?.drawing) intervals.push(ts - previous.ts);
    previous = { ts, drawing: f.drawing };
  }
  return {
    label,
    seconds: wall,
    mainThreadPct: ((task1 - task0) / wall) * 100,
    framesPerS: (end.frames - start.frames) / wall,
    work,
    intervals,
  };
}

function quantile(values: readonly number[], q: number): number {
  const s = [...values].sort((a, b) => a - b);
  if (s.length === 0) return Number.NaN;
  return s[Math.min(s.length - 1, Math.ceil(q * s.length) - 1)] as number;
}

const f1 = (v: number) => (Number.isFinite(v) ? v.toFixed(1) : "—");

function row(w: Window): string {
  return (
    `${w.label.padEnd(24)} main thread ${f1(w.mainThreadPct).padStart(5)} %  frames/s ${f1(w.framesPerS).padStart(5)}  ` +
    `frame work p50 ${f1(quantile(w.work, 0.5))} p95 ${f1(quantile(w.work, 0.95))} ms  ` +
    `interval p50 ${f1(quantile(w.intervals, 0.5))} p95 ${f1(quantile(w.intervals, 0.95))} ms  (${w.work.length} frames, ${f1(w.seconds)} s)`
  );
}

async function logIn(page: Page, url: string): Promise<void> {
  await page.goto(url);
  await page.getByLabel("Username").fill("admin");
  await page.getByLabel("Password").fill(PASSWORD);
  await page.getByRole("button", { name: "Log in" }).click();
  await page.locator("#dashboard").waitFor();
}

/** Wait until the 3D view has drawn and stopped drawing (the first frames after load are not idle). */
async function settle(page: Page): Promise<void> {
  await page.waitForFunction(
    () => (window.__ddr?.framesDrawn ?? 0) > 0 && window.__ddr?.lastSnapshot !== null,
    null,
    {
      timeout: 60_000,
    },
  );
  await page.waitForFunction(() => window.__ddr?.drawing === false, null, { timeout: 60_000 });
  await page.waitForTimeout(1000);
}

async function runCase(
  browser: Browser,
  root: string,
  scene: string,
  label: string,
  speed: number,
): Promise<Window[]> {
  const dir = await mkdtemp(path.join(root, `${label}-x${speed}-`));
  const system = await boot(dir, scene, speed);
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  try {
    await context.addInitScript(instrumentFrames);
    const page = await context.newPage();
    const cdp = await context.newCDPSession(page);
    await cdp.send("Performance.enable", { timeDomain: "timeTicks" });
    await logIn(page, system.url);
    await settle(page);
    const idle = await measure(page, cdp, `${label} ${speed}× idle`, IDLE_S);
    await page.locator("#start").click({ timeout: 60_000 });
    await page.waitForFunction(() => window.__ddr?.lastSnapshot?.robot.moving === true, null, {
      timeout: 60_000,
    });
    const active = await measure(page, cdp, `${label} ${speed}× active`, ACTIVE_S);
    return [idle, active];
  } finally {
    await context.close();
    await system.stop();
  }
}

async function main(): Promise<void> {
  const root = await mkdtemp(path.join(os.tmpdir(), "ddr-bench-client-"));
  const scene40 = path.join(root, "bench-40x40.json");
  await writeFile(scene40, JSON.stringify(room40()));
  const browser = await chromium.launch(LAUNCH);
  const misses: string[] = [];
  try {
    const rooms: Array<[string, string]> = [
      ["10×10", path.resolve("sim/scenes/furnished-10x10.json")],
      ["40×40", scene40],
    ];
    process.stdout.write(
      `client.bench: dashboard at 1280×800 in ${LAUNCH.executablePath ?? "chromium"} (SwiftShader WebGL), idle ${IDLE_S} s, active ${ACTIVE_S} s, ` +
        `${os.cpus().length} CPUs (${os.cpus()[0]?.model ?? "?"}), load ${os
          .loadavg()
          .map((l) => l.toFixed(1))
          .join(" ")}\n`,
    );
    for (const [label, scene] of rooms) {
      for (const speed of [1, 10]) {
        const [idle, active] = await runCase(browser, root, scene, label, speed);
        if (!idle || !active) throw new Error("a case measured nothing");
        process.stdout.write(`${row(idle)}\n${row(active)}\n`);
        if (idle.framesPerS > TARGET.idleFramesPerS)
          misses.push(`${idle.label}: ${f1(idle.framesPerS)} frames/s (target ${TARGET.idleFramesPerS})`);
        if (idle.mainThreadPct > TARGET.idleMainThreadPct)
          misses.push(
            `${idle.label}: main thread ${f1(idle.mainThreadPct)} % (target ≤ ${TARGET.idleMainThreadPct} %)`,
          );
        if (active.work.length === 0) misses.push(`${active.label}: no frame drawn while the robot moved`);
        if (speed === 10) {
          const work = quantile(active.work, 0.95);
          const interval = quantile(active.intervals, 0.95);
          if (!(work <= TARGET.activeFrameWorkP95Ms))
            misses.push(
              `${active.label}: frame work p95 ${f1(work)} ms (target ≤ ${TARGET.activeFrameWorkP95Ms})`,
            );
          if (!(interval <= TARGET.activeFrameIntervalP95Ms))
            misses.push(
              `${active.label}: frame interval p95 ${f1(interval)} ms (target ≤ ${TARGET.activeFrameIntervalP95Ms})`,
            );
        }
      }
    }
  } finally {
    await browser.close();
    await rm(root, { recursive: true, force: true });
  }
  process.stdout.write(
    misses.length === 0
      ? "client.bench: all targets met\n"
      : `client.bench: MISSED\n  ${misses.join("\n  ")}\n`,
  );
  if (misses.length > 0) process.exitCode = 1;
}

await main();

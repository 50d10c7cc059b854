import { expect, test } from "./fixtures.js";
import { canvasStats, distance, drawnRobot, logIn, waitUntilStill } from "./helpers.js";
test.use({ systemLabel: "timing" });
test("timing", async ({ page }) => {
  const t0 = Date.now();
  const lap = (what: string) => process.stdout.write(`${what}: ${Date.now() - t0} ms\n`);
  lap("fixture ready");
  await logIn(page);
  lap("logged in");
  await canvasStats(page);
  lap("canvas stats");
  const before = await drawnRobot(page);
  await page.locator("#start").click();
  await expect(page.locator("#phase")).toHaveText("cleaning");
  lap("cleaning");
  await expect
    .poll(async () => distance(await drawnRobot(page), before), { timeout: 20000 })
    .toBeGreaterThan(1);
  lap("moved 1");
  const f0 = await page.evaluate(() => window.__ddr?.framesDrawn ?? 0);
  await page.waitForTimeout(1000);
  const f1 = await page.evaluate(() => window.__ddr?.framesDrawn ?? 0);
  lap(`fps ${f1 - f0}`);
  const lt = await page.evaluate(
    () =>
      new Promise<string>((resolve) => {
        const tasks: number[] = [];
        const frames: number[] = [];
        const obs = new PerformanceObserver((l) => {
          for (const e of l.getEntries()) tasks.push(Math.round(e.duration));
        });
        obs.observe({ type: "longtask", buffered: false });
        let last = performance.now();
        const tick = () => {
          const n = performance.now();
          frames.push(Math.round(n - last));
          last = n;
          if (frames.length < 40) requestAnimationFrame(tick);
          else {
            obs.disconnect();
            resolve(
              `long tasks ${tasks.length}: ${tasks.slice(0, 20).join(",")} | frame gaps ${frames.join(",")}`,
            );
          }
        };
        requestAnimationFrame(tick);
      }),
  );
  process.stdout.write(lt + "\n");
  const cdp = await page.context().newCDPSession(page);
  await cdp.send("Profiler.enable");
  await cdp.send("Profiler.start");
  await page.waitForTimeout(3000);
  const { profile } = (await cdp.send("Profiler.stop")) as {
    profile: {
      nodes: Array<{ id: number; callFrame: { functionName: string; url: string; lineNumber: number } }>;
      samples: number[];
      timeDeltas: number[];
    };
  };
  const self = new Map<string, number>();
  const byId = new Map(profile.nodes.map((n) => [n.id, n]));
  profile.samples.forEach((id, i) => {
    const n = byId.get(id);
    const k = `${n?.callFrame.functionName || "(anon)"} ${n?.callFrame.url.split("/").pop()}:${n?.callFrame.lineNumber}`;
    self.set(k, (self.get(k) ?? 0) + (profile.timeDeltas[i] ?? 0));
  });
  process.stdout.write(
    [...self.entries()]
      .sort((a, b) => b[1] - a[1])
      .slice(0, 25)
      .map(([k, v]) => `${Math.round(v / 1000)}ms ${k}`)
      .join("\n") + "\n",
  );
  const path: string[] = [];
  for (let i = 0; i < 20; i++) {
    const r = await drawnRobot(page);
    const s = await page.evaluate(() => window.__ddr?.lastSnapshot);
    path.push(
      `${r.x.toFixed(2)},${r.y.toFixed(2)} sim ${s?.robot.x.toFixed(2)},${s?.robot.y.toFixed(2)} t=${s?.t}`,
    );
    await page.waitForTimeout(100);
  }
  process.stdout.write(path.join("\n") + "\n");
  await page.locator("#stop").click();
  await expect(page.locator("#phase")).toHaveText("stopped");
  lap("stopped");
  await waitUntilStill(page);
  lap("still");
});

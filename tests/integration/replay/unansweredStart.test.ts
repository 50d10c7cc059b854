import { mkdtemp, rm } from "node:fs/promises";
import os from "node:os";
import path from "node:path";
import { afterAll, expect, it } from "vitest";
import type { RunFile } from "../../../shared/runFile.js";
import { CleanerComponent } from "../../../server/composition/CleanerComponent.js";
import { UNBEGUN_START_MS } from "../../../server/replay/RunRecorder.js";
import { startRecordedSystem } from "../../helpers/recordedSystem.js";

const dirs: string[] = [];
afterAll(async () => {
  for (const d of dirs) await rm(d, { recursive: true, force: true });
});

// A START nobody answers (the cleaner is down: the console says 504) left the recorder holding its tape for
// ever: every reading since was kept (3608 of them in this half hour), and the next run's recording began
// at that old START with all of them.
it("a START the cleaner never answered is let go: the next run is recorded from its own START", async () => {
  const root = await mkdtemp(path.join(os.tmpdir(), "ddr-unanswered-"));
  dirs.push(root);
  const { system, recorder, files, driver, now, command } = await startRecordedSystem(root);
  try {
    const sim = system.sim;
    if (!sim) throw new Error("no sim");
    const cleaner = system.components.names().find((n) => n.startsWith("cleaner"));
    if (!cleaner) throw new Error(`no cleaner among ${system.components.names().join(", ")}`);
    await system.components.remove(cleaner);
    await command("start", 1); // nobody answers
    await driver.runFor(3 * UNBEGUN_START_MS); // readings, two a second

    const robot = system.context.fleet[0];
    if (!robot) throw new Error("no robot in the fleet");
    await system.components.add(new CleanerComponent(system.context, robot));
    await driver.runUntil(() => now()?.robotConnected === true && now()?.conditions.sonar1 != null, {
      what: "the cleaner back, the robot at the start",
    });
    const startT = sim.simTime();
    await command("start", 2);
    await driver.runUntil(() => (now()?.moves ?? 0) >= 10, { what: "10 moves" });
    await command("stop", 2);
    await driver.runUntil(() => now()?.phase === "stopped", { what: "stopped" });
    await driver.settle();
    await recorder.stop();

    expect(files).toHaveLength(1);
    const file = files[0] as RunFile;
    expect(file.timeline.filter((e) => e.type === "start")).toHaveLength(1);
    expect(file.result.startT).toBeGreaterThanOrEqual(startT);
    // nothing from the half hour before: the first entry is at or after this run's START
    expect(file.timeline[0]?.t).toBeGreaterThanOrEqual(startT);
    expect(file.timeline.filter((e) => e.type === "sensor").length).toBeLessThan(200);
  } finally {
    await system.stop();
  }
}, 300_000);

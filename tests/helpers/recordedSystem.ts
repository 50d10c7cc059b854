import path from "node:path";
import { VirtualClock } from "../../shared/clock.js";
import { silentLogger } from "../../shared/logger.js";
import { CmdSchema } from "../../shared/messages.js";
import type { RunFile } from "../../shared/runFile.js";
import type { RobotState } from "../../shared/state.js";
import { topics } from "../../shared/topics.js";
import { RunRecorder } from "../../server/replay/RunRecorder.js";
import { startSystem, type System } from "../../server/system.js";
import { VirtualTimeDriver } from "../../server/tools/VirtualTimeDriver.js";

const ROOT = path.resolve(import.meta.dirname, "../..");

export interface RecordedSystem {
  system: System;
  recorder: RunRecorder;
  /** the recordings the recorder finished, in order */
  files: RunFile[];
  driver: VirtualTimeDriver;
  /** the robot's latest state */
  now: () => RobotState | null;
  /** START or STOP from user `tester`, with id `t-{cmd}-{n}` */
  command: (cmd: "start" | "stop", n: number) => Promise<void>;
}

/**
 * An in-process system (no console) on a virtual clock in `root`, furnished-10x10, with a RunRecorder of
 * the robot's sim whose files are kept in memory; started, the robot connected and seen at the start.
 */
export async function startRecordedSystem(
  root: string,
  strategy: "default" | "seed" = "default",
): Promise<RecordedSystem> {
  const clock = new VirtualClock(0);
  const system = await startSystem(
    {
      roles: ["broker", "sim", "devices", "cleaner", "robot"],
      mqttPort: 0,
      simPort: 0,
      hueMockPort: 0,
      dataDir: path.join(root, "data"),
      mapsDir: path.join(root, "maps"),
      scene: path.join(ROOT, "sim/scenes/furnished-10x10.json"),
      clockStart: "10:00",
      logLevel: "silent",
      blinkMs: 5000,
      strategy,
    },
    { clock, simTickMs: 250 },
  );
  try {
    const sim = system.sim;
    if (!sim) throw new Error("no sim");
    const robot = system.config.robotId;
    const files: RunFile[] = [];
    const recorder = new RunRecorder({
      robot,
      runner: sim,
      bus: await system.connectBus("recorder"),
      mapsDir: path.join(root, "maps"),
      defaults: { strategy, useMap: true },
      wallNow: () => 0,
      sink: (f) => Promise.resolve(void files.push(f)),
      logger: silentLogger,
    });
    await recorder.start();
    const bus = await system.connectBus("test");
    let state: RobotState | null = null;
    await bus.subscribe(topics.state(robot), (s) => (state = s));
    const now = (): RobotState | null => state;
    const driver = new VirtualTimeDriver({ clock, inFlight: system.inFlight });
    const command = (cmd: "start" | "stop", n: number) =>
      bus.publish(topics.cmd(robot), CmdSchema.parse({ cmd, id: `t-${cmd}-${n}`, user: "tester" }));
    await driver.runUntil(() => now()?.robotConnected === true && now()?.conditions.sonar1 != null, {
      what: "the robot at the start",
    });
    return { system, recorder, files, driver, now, command };
  } catch (err) {
    await system.stop();
    throw err;
  }
}

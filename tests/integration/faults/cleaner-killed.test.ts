import { spawn, type ChildProcess } from "node:child_process";
import { randomBytes } from "node:crypto";
import { existsSync } from "node:fs";
import { mkdir, mkdtemp, readFile, rm, writeFile } from "node:fs/promises";
import os from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { afterAll, afterEach, beforeAll, describe, expect, it } from "vitest";
import type { RunRecord } from "../../../shared/api.js";
import { startSystem, type System } from "../../../server/system.js";
import type { SimEvent } from "../../../sim/simTypes.js";
import { ApiClient } from "../../helpers/ApiClient.js";
import { buildChild, type ChildBuild } from "../../helpers/childBuild.js";
import { RecordingLogger } from "../../helpers/RecordingLogger.js";
import { startTestSystem, TEST_PASSWORD } from "../../helpers/testSystem.js";
import { FaultRecorder, faultSystemConfig } from "./faultSupport.js";
import { CHEAP_SCRYPT } from "../../helpers/cheapScrypt.js";
import { eventually } from "../../helpers/eventually.js";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../../..");
const SCENE = "sim/scenes/empty-8x8.json";
/** both processes run on the real clock at this speed: a tile takes 250 ms of real time */
const SIM_SPEED = 2;

/**
 * Issue 7, fault "the cleaner process is killed mid-run": this process runs broker, console, devices,
 * robot adapter and sim (real clock, SIM_SPEED 2); the cleaner runs as a real child process
 * (`ROLES=cleaner`, the product's server/main.ts) on the same broker with an MQTT_USERNAME/PASSWORD
 * account. The test SIGKILLs it mid-run and starts it again: the new cleaner finds its run journal in
 * DATA_DIR, halts the robot (an `h` move reaches the sim), switches the blinker off, and comes back idle
 * saying why, so the console's history records the run as interrupted.
 */
describe("fault: the cleaner process is killed mid-run", () => {
  let system: System | undefined;
  let root: string | undefined;
  const children: ChildProcess[] = [];
  let main: ChildBuild;
  beforeAll(async () => {
    main = await buildChild("server/main.ts");
  });
  afterAll(async () => {
    await main?.remove();
  });
  afterEach(async () => {
    for (const child of children)
      if (child.exitCode === null && child.signalCode === null) child.kill("SIGKILL");
    children.length = 0;
    await system?.stop();
    if (root) await rm(root, { recursive: true, force: true });
    system = root = undefined;
  });

  it("on restart the run shows as interrupted in the history and the robot is halted", async () => {
    root = await mkdtemp(path.join(os.tmpdir(), "ddr-cleaner-killed-"));
    const account = { username: "ddr-fault-cleaner", password: randomBytes(18).toString("base64url") };
    const cleanerData = path.join(root, "cleaner-data");
    system = await startSystem(
      faultSystemConfig(root, {
        roles: ["broker", "console", "devices", "robot", "sim"],
        mqttUsername: account.username,
        mqttPassword: account.password,
        mqttPort: 0,
        scene: SCENE,
        simSpeed: SIM_SPEED,
        blinkMs: 1000,
      }),
      { passwordCost: CHEAP_SCRYPT },
    );
    const sys = system;
    const sim = sys.sim;
    if (!sim) throw new Error("the system runs no sim");
    const simEvents: SimEvent[] = [];
    sim.onEvent((e) => simEvents.push(e));
    const rec = await FaultRecorder.on(await sys.connectBus("recorder"));
    const api = new ApiClient(sys.url);
    expect((await api.login("admin", TEST_PASSWORD)).status).toBe(200);

    let stderr = "";
    const startCleaner = () => {
      const child = spawn(process.execPath, [main.entry], {
        cwd: ROOT,
        env: {
          ...process.env,
          ROLES: "cleaner",
          MQTT_URL: `mqtt://127.0.0.1:${sys.ports.mqtt}`,
          MQTT_USERNAME: account.username,
          MQTT_PASSWORD: account.password,
          DATA_DIR: cleanerData,
          MAPS_DIR: path.join(root ?? "", "maps"),
          SCENE,
          SIM_SPEED: String(SIM_SPEED),
          // the devices and the sim live in the other process: a busy machine that stalls one of the two
          // must not make their readings look stale nor a move look lost (clock ms: 5 min at SIM_SPEED 2)
          SENSOR_TIMEOUT_MS: "600000",
          MOVE_TIMEOUT_MS: "600000",
          LOG_LEVEL: "warn",
        },
        stdio: ["ignore", "ignore", "pipe"],
      });
      child.stderr?.on("data", (c: Buffer) => (stderr += c.toString()));
      children.push(child);
      return child;
    };
    const exited = (child: ChildProcess) =>
      new Promise<void>((resolve) =>
        child.exitCode !== null || child.signalCode !== null
          ? resolve()
          : child.once("exit", () => resolve()),
      );

    // 1. the cleaner runs in its own process and cleans
    const first = startCleaner();
    // a process start: more than the default 20 s at load 25
    await eventually(
      () => rec.ready && rec.state?.phase === "idle",
      () => `the child cleaner ready (${stderr})`,
      90_000,
    );
    expect((await api.json("POST", "/api/robots/ddr/start")).status).toBe(202);
    await eventually(() => rec.state?.phase === "cleaning" && rec.moves.length >= 3, "3 moves");
    const journal = path.join(cleanerData, "cleaner-run-ddr.json");
    expect(existsSync(journal)).toBe(true);
    const history = async () => (await api.json<{ runs: RunRecord[] }>("GET", "/api/history")).body.runs;
    await eventually(async () => (await history())[0]?.outcome === "running", "the console saw the run");

    // 2. kill -9 mid-run: nothing of the cleaner runs any more, the run's end is never published
    first.kill("SIGKILL");
    await exited(first);
    expect(rec.state?.phase).toBe("cleaning");
    const moves = rec.moves.length;
    const events = simEvents.length;
    const lampCtrl = rec.lampCtrl.length;

    // 3. started again: it finds the journal, halts the robot, and comes back idle saying why
    startCleaner();
    await eventually(
      () => rec.state?.phase === "idle" && /interrupted/.test(rec.state.message ?? ""),
      () => `the restarted cleaner's state (${stderr})`,
      90_000,
    );
    expect(rec.state?.message).toBe(
      "the run started by admin was interrupted: the cleaner restarted mid-run; the robot was halted",
    );
    expect(rec.moves.slice(moves).map((m) => m.move)).toEqual(["h"]);
    await eventually(
      () => simEvents.slice(events).some((e) => e.type === "moveDone" && e.kind === "halt"),
      "the sim halted",
    );
    expect(sim.world.snapshot().robot.moving).toBe(false);
    expect(existsSync(journal)).toBe(false);
    // the lamp: the restarted blinker and the recovery both say off, and the bridge's light is off
    await eventually(() => rec.bridgeLightOn === false, "the bridge's light off");
    expect(rec.lampCtrl.slice(lampCtrl).every((c) => c.payload === "off")).toBe(true);
    expect(rec.logs.map((l) => l.message)).toContain(rec.state?.message);

    // 4. the console's history: the run is interrupted, and says why
    await eventually(async () => (await history())[0]?.outcome !== "running", "the history to close the run");
    const runs = await history();
    expect(runs).toHaveLength(1);
    expect(runs[0]).toMatchObject({
      outcome: "interrupted",
      user: "admin",
      message:
        "the run started by admin was interrupted: the cleaner restarted mid-run; the robot was halted",
    });
    expect(runs[0]?.moves).toBeGreaterThanOrEqual(3);
  }, 180_000);

  it("keeps the journal exactly while a run is on; a corrupt journal at boot still halts the robot", async () => {
    root = await mkdtemp(path.join(os.tmpdir(), "ddr-journal-"));
    const dataDir = path.join(root, "data");
    const journal = path.join(dataDir, "cleaner-run-ddr.json");
    await mkdir(dataDir, { recursive: true });
    await writeFile(journal, '{"robot":"ddr","room":'); // a power cut mid-write (not atomic: hand-made)
    const log = new RecordingLogger();
    const t = await startTestSystem({ dataDir, logLevel: "warn" }, { simTickMs: 250, logger: log });
    try {
      const rec = await FaultRecorder.on(await t.system.connectBus("recorder"));
      await t.runUntil(() => rec.ready, { what: "ready" });
      // the retained state tells what happened at boot; the journal is gone
      expect(rec.state?.message).toBe(
        "the run was interrupted: the cleaner restarted mid-run; the robot was halted",
      );
      expect(existsSync(journal)).toBe(false);
      const told = log.lines.find((l) => l.msg === rec.state?.message);
      expect(told?.level).toBe("warn");
      expect(told?.data.journal).toMatch(/cleaner-run-ddr\.json is not a run journal: not valid JSON/);

      expect((await t.api.login("admin", TEST_PASSWORD)).status).toBe(200);
      expect((await t.api.json("POST", "/api/robots/ddr/start")).status).toBe(202);
      await t.runUntil(() => rec.state?.phase === "cleaning", { what: "cleaning" });
      expect(rec.moves[0]?.seq).toBe(1); // seq 0 was the halt at boot
      expect(JSON.parse(await readFile(journal, "utf8"))).toEqual({
        robot: "ddr",
        room: "empty-8x8",
        user: "admin",
        startedAt: rec.state?.startedAt,
      });
      expect(rec.state?.message).toBeNull();
      expect((await t.api.json("POST", "/api/robots/ddr/stop")).status).toBe(202);
      await t.runUntil(() => rec.state?.phase === "stopped", { what: "stopped" });
      expect(existsSync(journal)).toBe(false);
    } finally {
      await t.stop();
    }
  });
});

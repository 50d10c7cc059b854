import { afterAll, beforeAll, describe, expect, it } from "vitest";
import type { HistoryReply } from "../../../shared/api.js";
import type { RobotEvent } from "../../../shared/messages.js";
import type { RobotState } from "../../../shared/state.js";
import { FACINGS } from "../../../shared/tiles.js";
import { topics } from "../../../shared/topics.js";
import { CleanerComponent } from "../../../server/composition/CleanerComponent.js";
import { parseRunFile } from "../../../server/replay/parseRunFile.js";
import { UNBEGUN_START_MS } from "../../../server/replay/RunRecorder.js";
import { PhysicalRobotEmulator } from "../../../server/robot/PhysicalRobotEmulator.js";
import { silentLogger } from "../../../shared/logger.js";
import { eventually } from "../../helpers/eventually.js";
import { startTestSystem, TEST_PASSWORD, type TestSystem } from "../../helpers/testSystem.js";

/**
 * A physical robot's run (ROBOT=physical, the robot emulator on the system's broker and, for its body, the
 * sim over TCP) is recorded as a playback run file: the poses and collisions the robot reported, served with
 * its history row, valid, and refused by verify with a plain reason instead of a re-simulation.
 */
describe("a physical robot's run is recorded for playback", () => {
  let t: TestSystem;
  let robot: PhysicalRobotEmulator | null = null;

  beforeAll(async () => {
    // the lamp is not under test here: it blinks every 5 s, not 500 ms (R-BlinkHue tests that), which spares
    // the run hundreds of lamp messages and Hue requests
    t = await startTestSystem({ robot: "physical", scene: "sim/scenes/furnished-10x10.json", blinkMs: 5000 });
    expect((await t.api.login("admin", TEST_PASSWORD)).status).toBe(200);
  });
  afterAll(async () => {
    await robot?.stop();
    await t?.stop();
  });

  it("records its reported poses and bumps, serves the file and says it cannot be re-simulated", async () => {
    // what the robot reported (its collisions) and the pose the cleaner tracked from its answers, seen apart
    const watch = await t.system.connectBus("test-playback-watch");
    const poses: Array<RobotState["pose"]> = [];
    const collisions: string[] = [];
    let running = false;
    await watch.subscribe(topics.state("ddr"), (s) => {
      running ||= s.phase === "cleaning";
      const last = poses.at(-1);
      if (running && (!last || JSON.stringify(last) !== JSON.stringify(s.pose))) poses.push(s.pose);
    });
    await watch.subscribe(topics.event("ddr"), (e: RobotEvent) => {
      if (running && e.type === "collision") collisions.push(e.object);
    });

    robot = new PhysicalRobotEmulator({
      robotId: "ddr",
      simHost: "127.0.0.1",
      simPort: t.system.ports.sim,
      bus: await t.system.connectBus("robot-emulator", "robot"),
      clock: t.clock,
      logger: silentLogger,
      inFlight: t.system.inFlight,
    });
    await robot.start();
    await t.runUntil(() => t.latest().robotConnected && t.latest().conditions.sonar1 !== null, {
      what: "the physical robot connected",
    });
    expect((await t.api.json("POST", "/api/robots/ddr/start")).status).toBe(202);
    await t.runUntil(() => t.latest().phase === "done", { maxSimMs: 30 * 60_000, what: "done" });
    const runs = async () => (await t.api.json<HistoryReply>("GET", "/api/history")).body.runs;
    await eventually(async () => (await runs())[0]?.recorded === true, "the run's recording");
    const [run] = await runs();
    if (!run) throw new Error("no run");

    const got = await t.api.request("GET", `/api/history/${run.id}/recording`);
    expect(got.status).toBe(200);
    const file = parseRunFile(await got.text()); // the run file's schema (shared/runFile.ts), or it throws
    expect(file).toMatchObject({ kind: "playback", robot: "ddr", world: null, savedMap: null });
    expect(file.scene.name).toBe("furnished-10x10");
    expect(file.result).toMatchObject({ outcome: "done", moves: { total: run.moves }, bumps: run.bumps });

    const filePoses = file.timeline.flatMap((e) => (e.type === "pose" ? [e] : []));
    expect(filePoses.length).toBeGreaterThan(10);
    expect(filePoses.map(({ x, y, heading }) => ({ x, y, heading }))).toEqual(
      poses.map((p) => ({ x: p.col + 0.5, y: p.row + 0.5, heading: FACINGS.indexOf(p.facing) * 90 })),
    );
    expect(file.timeline.flatMap((e) => (e.type === "bump" ? [e.object] : []))).toEqual(collisions);
    expect(collisions.length).toBe(run.bumps);
    expect(run.bumps).toBeGreaterThan(0); // the furniture stops it more than once
    // the robot really is where the recording ends: the emulator's body, the sim's ground truth
    const truth = t.system.sim?.world.pose();
    expect({
      col: Math.floor(file.result.finalPose.x),
      row: Math.floor(file.result.finalPose.y),
      facing: file.result.finalPose.facing,
    }).toEqual({ col: truth?.col, row: truth?.row, facing: truth?.facing });

    const verify = await t.api.json<{ error: string }>("POST", `/api/recordings/${run.id}/verify`);
    expect(verify).toEqual({
      status: 409,
      body: { error: "a physical robot's run is played back as it was reported, never re-simulated" },
    });
  });

  // A START nobody answered (the cleaner down) stayed the open run: the next run's file began at it, with
  // hours of nothing to play before this run's START.
  it("lets go of a START its cleaner never answered: the next run's file begins at its own START", async () => {
    const cleaner = t.system.components.names().find((n) => n.startsWith("cleaner"));
    const fleetRobot = t.system.context.fleet[0];
    if (!cleaner || !fleetRobot) throw new Error("no cleaner");
    await t.system.components.remove(cleaner);
    const bus = await t.system.connectBus("test-unanswered");
    await bus.publish(topics.cmd("ddr"), { cmd: "start", id: "nobody-answers", user: "tester" });
    await t.runFor(UNBEGUN_START_MS + 60_000);
    await t.system.components.add(new CleanerComponent(t.system.context, fleetRobot));
    t.system.sim?.carryBack();
    await t.runUntil(() => t.latest().robotConnected && t.latest().conditions.sonar1 !== null, {
      what: "the cleaner back, the robot at the start",
    });
    const startedAt = t.clock.now();
    expect((await t.api.json("POST", "/api/robots/ddr/start")).status).toBe(202);
    await t.runUntil(() => t.latest().moves >= 5, { what: "5 moves" });
    expect((await t.api.json("POST", "/api/robots/ddr/stop")).status).toBe(202);
    await t.runUntil(() => t.latest().phase === "stopped", { what: "stopped" });
    const runs = async () => (await t.api.json<HistoryReply>("GET", "/api/history")).body.runs;
    await eventually(async () => (await runs())[0]?.recorded === true, "the second run's recording");
    const [run] = await runs();
    const file = parseRunFile(
      await (await t.api.request("GET", `/api/history/${run?.id ?? 0}/recording`)).text(),
    );
    expect(file.timeline.filter((e) => e.type === "start")).toHaveLength(1);
    expect(file.result.startT).toBeGreaterThanOrEqual(startedAt);
  });
});

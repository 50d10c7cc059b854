import { afterEach, describe, expect, it } from "vitest";
import type { Effect, SessionEvent } from "../../server/cleaner/session/index.js";
import { CleanerComponent } from "../../server/composition/CleanerComponent.js";
import type { RobotState } from "../../shared/state.js";
import { startTestSystem, TEST_PASSWORD, type TestSystem } from "../helpers/testSystem.js";

/**
 * The cleaner holds a timer only while its session needs one (a sensor deadline, a move timeout, a wait),
 * exactly one, due at the deadline. Seen two ways: the ticks the session is sent (each one when a `timer`
 * effect asked for it, none while idle), and the VirtualClock's own count of pending timers when the
 * cleaner is taken out of the running system (what goes with it is what it held).
 */
describe("the cleaner's timer", () => {
  let t: TestSystem | undefined;
  afterEach(async () => {
    await t?.stop();
    t = undefined;
  });

  /** The whole system on `scene`, logged in, the robot seen at its start; every cleaner step noted. */
  const boot = async (scene: string) => {
    const steps: Array<{ event: SessionEvent; effects: readonly Effect[] }> = [];
    const sys = await startTestSystem(
      { scene, blinkMs: 5000 },
      { simTickMs: 250, onCleanerStep: (s) => steps.push(s) },
    );
    t = sys;
    expect((await sys.api.login("admin", TEST_PASSWORD)).status).toBe(200);
    await sys.runUntil(() => sys.latest().conditions.sonar1 !== null, {
      what: "the robot seen at its start",
    });
    const cleaner = () => {
      const c = sys.system.components.get("cleaner-ddr", CleanerComponent)?.cleaner;
      if (!c) throw new Error("no cleaner-ddr running");
      return c;
    };
    const command = async (cmd: "start" | "stop") =>
      expect((await sys.api.json("POST", `/api/robots/ddr/${cmd}`)).status).toBe(202);
    const until = (phase: RobotState["phase"]) =>
      sys.runUntil(() => sys.latest().phase === phase, { what: phase, maxSimMs: 10 * 60_000 });
    const ticks = () => steps.filter((s) => s.event.type === "tick").length;
    /** how many clock timers go away with the cleaner */
    const heldByCleaner = async () => {
      const before = sys.clock.pending();
      await sys.system.components.remove("cleaner-ddr");
      return before - sys.clock.pending();
    };
    return { sys, steps, cleaner, command, until, ticks, heldByCleaner };
  };

  it("none while idle, after STOP and after a run done; while cleaning, each tick when a timer asked", async () => {
    // the bag stands in the second lane for 20 s: the run waits for its recheck, on the timer
    const { sys, steps, cleaner, command, until, ticks, heldByCleaner } = await boot(
      "tests/requirements/scenes/bag-6x6.json",
    );
    await sys.runFor(5000); // sensors and sonars come in: an idle cleaner asks for nothing
    expect(ticks(), "ticks sent to an idle session").toBe(0);
    expect(cleaner().timerAt).toBeNull();

    await command("start");
    await until("cleaning");
    await sys.runUntil(() => sys.latest().moves >= 3, { what: "three moves" });
    expect(cleaner().timerAt).toBeGreaterThan(sys.clock.now());
    await command("stop");
    await until("stopped");
    const atStop = ticks();
    await sys.runFor(10_000);
    expect(ticks() - atStop, "ticks sent after STOP").toBe(0);
    expect(cleaner().timerAt).toBeNull();

    // carried back to the start (the sim's answer is waited for on a timer of its own, gone with it)
    expect((await sys.api.json("POST", "/api/robots/ddr/room/reset")).status).toBe(200);
    await command("start");
    await until("done");
    // every tick came when the session's latest timer effect before it said, to the ms
    let asked: number | null = null;
    const early: string[] = [];
    let fired = 0;
    for (const { event, effects } of steps) {
      if (event.type === "tick") {
        fired++;
        if (event.now !== asked) early.push(`tick at ${event.now}, the timer asked for ${asked}`);
      }
      for (const e of effects) if (e.type === "timer") asked = e.at;
    }
    expect(early).toEqual([]);
    expect(fired, "the recheck waits ended on the timer").toBeGreaterThan(0);
    const atDone = ticks();
    await sys.runFor(10_000);
    expect(ticks() - atDone, "ticks sent after the run was done").toBe(0);
    expect(cleaner().timerAt).toBeNull();
    expect(await heldByCleaner()).toBe(0);
  });

  it("cleaning: exactly one clock timer, the one the session asked for", async () => {
    const { sys, cleaner, command, until, heldByCleaner } = await boot("sim/scenes/empty-8x8.json");
    await command("start");
    await until("cleaning");
    await sys.runUntil(() => sys.latest().moves >= 2, { what: "two moves" });
    // its next deadline: a move's timeout or a reading's (the sensors speak every second)
    const at = cleaner().timerAt;
    expect(at).not.toBeNull();
    expect(sys.clock.nextAt()).toBeLessThanOrEqual(at ?? -1);
    expect(await heldByCleaner()).toBe(1);
  });
});

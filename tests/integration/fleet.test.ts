import { readFile } from "node:fs/promises";
import path from "node:path";
import { afterEach, describe, expect, it } from "vitest";
import type { RobotListEntry } from "../../shared/api.js";
import type { SonarReading } from "../../shared/messages.js";
import { topicFilter } from "../../shared/topicTable.js";
import { topics } from "../../shared/topics.js";
import { startTestSystem, TEST_PASSWORD, type TestSystem } from "../helpers/testSystem.js";

const SCENES = {
  ddr: "tests/integration/scenes/fleet-hall-5x5.json",
  ddr2: "tests/integration/scenes/fleet-study-6x4.json",
  ddr3: "tests/integration/scenes/fleet-kitchen-4x6.json",
} as const;
const ROOMS = { ddr: "fleet-hall-5x5", ddr2: "fleet-study-6x4", ddr3: "fleet-kitchen-4x6" } as const;
type Robot = keyof typeof SCENES;
const ALL: Robot[] = ["ddr", "ddr2", "ddr3"];
const HUE_USER = "fleet-test-whitelisted-user";
const ENDED = ["done", "stopped"];

/**
 * A fleet in one process (ROBOTS, SCENES, HUE_LIGHTS) on the embedded broker and the virtual clock: each
 * robot has its own sim (own TCP port), adapter, cleaner, blinker and map, and no component acts on
 * another robot's commands, sonars or lamp.
 */
describe("a fleet of robots in one deployment", () => {
  let t: TestSystem | undefined;
  afterEach(async () => {
    await t?.stop();
    t = undefined;
  });

  const startFleet = async (robots: Robot[], extra: Parameters<typeof startTestSystem>[0] = {}) => {
    const sys = await startTestSystem(
      { robots, scenes: robots.map((r) => SCENES[r]), hueUsername: HUE_USER, ...extra },
      { simTickMs: 250 },
    );
    t = sys;
    expect((await sys.api.login("admin", TEST_PASSWORD)).status).toBe(200);
    await sys.runUntil(
      () => robots.every((r) => sys.latest(r).robotConnected && sys.latest(r).conditions.sonar1 !== null),
      { what: "every robot connected and seen by its sonar1" },
    );
    return sys;
  };

  it("cleans three rooms at once to done, each robot in its own room, and saves three maps", async () => {
    const sys = await startFleet(ALL);
    const sims = sys.system.sims;
    expect([...sims.keys()]).toEqual(ALL);
    const ports = Object.values(sys.system.ports.sims);
    expect(new Set(ports).size).toBe(3); // SIM_PORT=0: three random ports, one per sim
    expect(sys.system.sim).toBe(sims.get("ddr"));

    const list = await sys.api.json<RobotListEntry[]>("GET", "/api/robots");
    expect(list.body.map((r) => [r.robot, r.room])).toEqual(ALL.map((r) => [r, ROOMS[r]]));
    for (const entry of list.body)
      expect(entry.presence, entry.robot).toMatchObject({
        cleaner: { online: true },
        blinker: { online: true },
        robot: { online: true },
        sim: { online: true },
      });

    for (const r of ALL) expect((await sys.api.json("POST", `/api/robots/${r}/start`)).status, r).toBe(202);
    await sys.runUntil(() => ALL.every((r) => sys.latest(r).phase === "cleaning"), { what: "all cleaning" });
    await sys.runUntil(() => ALL.every((r) => ENDED.includes(sys.latest(r).phase)), {
      maxSimMs: 20 * 60_000,
      what: "the end of every run",
    });

    for (const r of ALL) {
      const state = await sys.state(r);
      expect(state.phase, `${r}: ${state.message ?? ""}`).toBe("done");
      expect(state.progress).toBe(1);
      const world = sims.get(r)?.world;
      if (!world) throw new Error(`no sim for ${r}`);
      // Ground truth of the robot's own room: every tile its map calls free was entered by its centre.
      const visited = world.visitedGrid();
      const saved = JSON.parse(await readFile(path.join(sys.mapsDir, `${ROOMS[r]}.json`), "utf8")) as {
        room: string;
        cols: number;
        rows: number;
        cells: string[];
      };
      expect(saved).toMatchObject({
        room: ROOMS[r],
        cols: world.scene.room.cols,
        rows: world.scene.room.rows,
      });
      saved.cells.forEach((row, y) =>
        [...row].forEach((cell, x) => {
          if (cell === "0") expect(visited[y]?.[x], `${r} tile (${x},${y})`).toBe("1");
        }),
      );
      expect(world.pose()).toMatchObject({ col: state.end.col, row: state.end.row });
    }
    // The desk and the stool are in the study and the kitchen only: each map is its own room's.
    const cellsOf = async (r: Robot) =>
      (JSON.parse(await readFile(path.join(sys.mapsDir, `${ROOMS[r]}.json`), "utf8")) as { cells: string[] })
        .cells;
    expect((await cellsOf("ddr")).join("")).not.toContain("x");
    expect((await cellsOf("ddr2"))[1]).toBe("00xx00");
    expect((await cellsOf("ddr3"))[3]).toBe("00x0");
  });

  it("keeps commands, sonars and lamps apart: each robot's own HUE_LIGHTS light, STOP for one only", async () => {
    const sys = await startFleet(["ddr", "ddr2"], { hueLights: { ddr: "1", ddr2: "2" }, blinkMs: 500 });
    const probe = await sys.system.connectBus("fleet-probe");
    const lights: Array<{ on1: boolean; on2: boolean }> = [];
    await probe.subscribe(topics.hueMockLights(), (m) => {
      const on = (id: string) => m.lights.find((l) => l.id === id)?.on ?? false;
      lights.push({ on1: on("1"), on2: on("2") });
    });
    const sonars: Array<{ topic: string; reading: SonarReading }> = [];
    for (const filter of [topics.sensor("sonar1"), topics.sensor("sonar2"), topicFilter("robotSonar")])
      await probe.subscribe(filter, (reading, topic) => sonars.push({ topic, reading }));
    const ddrPose = () => sys.system.sims.get("ddr")?.world.pose();
    const before = ddrPose();

    expect((await sys.api.json("POST", "/api/robots/ddr2/start")).status).toBe(202);
    await sys.runUntil(() => sys.latest("ddr2").moves >= 4, { what: "ddr2 cleaning" });
    await sys.runFor(2000);
    expect(lights.some((l) => l.on2)).toBe(true); // ddr2's light blinks…
    expect(lights.some((l) => l.on1)).toBe(false); // …and ddr's stays off
    expect(sys.latest("ddr")).toMatchObject({ phase: "idle", moves: 0 });
    expect(sys.latest("ddr").lamp).not.toBe("on");
    expect(ddrPose()).toEqual(before); // ddr's sim robot never moved
    // Every sonar reading names its robot, on its robot's topic: ddr (the default robot) keeps the 2018 name.
    // ddr2's left its sonar1 beam, ddr's still sees its robot at start.
    expect(sonars.some((s) => s.reading.robot === "ddr2")).toBe(true);
    for (const { topic, reading } of sonars)
      expect(topic).toBe(
        reading.robot === "ddr" ? `ddr/sensors/${reading.origin}` : `ddr/ddr2/sensors/${reading.origin}`,
      );
    expect(sonars.every((s) => s.reading.robot === "ddr" || s.reading.robot === "ddr2")).toBe(true);
    expect(sys.latest("ddr").conditions.sonar1).not.toBeNull();

    expect((await sys.api.json("POST", "/api/robots/ddr/start")).status).toBe(202);
    await sys.runUntil(() => sys.latest("ddr").moves >= 2, { what: "ddr cleaning too" });
    const stop = await sys.api.json("POST", "/api/robots/ddr2/stop");
    expect(stop.status).toBe(202);
    await sys.runUntil(() => sys.latest("ddr2").phase === "stopped", { what: "ddr2 stopped" });
    await sys.runFor(1500);
    expect(sys.latest("ddr2")).toMatchObject({ reason: "user", lamp: "off" });
    expect(lights.at(-1)?.on2).toBe(false);
    expect(sys.latest("ddr").phase).toBe("cleaning"); // the STOP was ddr2's only
    const seen1 = lights.slice(-8).map((l) => l.on1);
    expect(seen1).toContain(true); // ddr's light blinks now
    expect(seen1).toContain(false);

    await sys.runUntil(() => ENDED.includes(sys.latest("ddr").phase), {
      maxSimMs: 10 * 60_000,
      what: "the end of ddr's run",
    });
    expect(sys.latest("ddr").phase).toBe("done");
    await expect(readFile(path.join(sys.mapsDir, `${ROOMS.ddr2}.json`))).rejects.toThrow(/ENOENT/);
    expect(JSON.parse(await readFile(path.join(sys.mapsDir, `${ROOMS.ddr}.json`), "utf8"))).toMatchObject({
      room: ROOMS.ddr,
    });
  });

  it("without HUE_LIGHTS drives the one lamp for the default robot only", async () => {
    const sys = await startFleet(["ddr", "ddr2"], { blinkMs: 500 });
    const probe = await sys.system.connectBus("fleet-probe");
    const on1: boolean[] = [];
    await probe.subscribe(topics.hueMockLights(), (m) =>
      on1.push(m.lights.find((l) => l.id === "1")?.on ?? false),
    );
    expect((await sys.api.json("POST", "/api/robots/ddr2/start")).status).toBe(202);
    await sys.runUntil(() => sys.latest("ddr2").moves >= 4, { what: "ddr2 cleaning" });
    await sys.runFor(2000);
    expect(sys.latest("ddr2").lamp).not.toBe("unknown"); // ddr2's blinker runs…
    expect(on1).not.toContain(true); // …but the lamp is ddr's
    expect((await sys.api.json("POST", "/api/robots/ddr/start")).status).toBe(202);
    await sys.runUntil(() => on1.includes(true), { what: "the lamp on for ddr", maxSimMs: 3000 });
  });
});

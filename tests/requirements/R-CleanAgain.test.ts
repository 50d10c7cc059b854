import { existsSync } from "node:fs";
import { readFile } from "node:fs/promises";
import path from "node:path";
import { describe, expect, it } from "vitest";
import type { HistoryReply } from "../../shared/api.js";
import { SavedMapSchema } from "../../server/cleaner/MapStore.js";
import type { RobotState } from "../../shared/state.js";
import { SimTestClient } from "../integration/sim/SimTestClient.js";
import { publicScene, systemPerTest, tilesWith, type RequirementSystem } from "./support.js";

/**
 * The room is the user's: after a run (done, or stopped part-way) anyone logged in carries the robot back
 * (POST /api/robots/{id}/room/reset) and cleans again, as often as they like, without a restart. The
 * cleaner then knows the robot is on the start pose, whatever the last run believed, so it never writes an
 * obstacle into its map that is not there.
 */
/**
 * A 2018 client on the sim's TCP port. Virtual time moves only when no frame is on its way
 * (InFlightCounter.count): this client's frames are counted as the robot adapter's are.
 */
async function legacyClient(sys: RequirementSystem) {
  // A 2018 client (no hello): the sim counts the frames it reads from and writes to it (InFlightCounter), so this
  // client counts its side too, or virtual time would wait for it forever.
  const client = await SimTestClient.connect(sys.t.system.ports.sim, "2018");
  const { inFlight } = sys.t.system;
  let heard = 0;
  client.socket.on("data", () => {
    inFlight.adapterIn += client.read - heard;
    heard = client.read;
  });
  const send = async (frame: string) => {
    inFlight.adapterOut++;
    await client.send(frame);
  };
  return { client, send };
}

describe("clean again: carry the robot back", () => {
  const boot = systemPerTest();
  const carryBack = (s: RequirementSystem) =>
    s.t.api.json<RobotState & { error?: string }>("POST", "/api/robots/ddr/room/reset");

  /** carried back: the sim's robot on the start pose at rest, the cleaner's state idle there, sonar1 sees it */
  const expectAtStart = async (s: RequirementSystem, reply: { status: number; body: RobotState }) => {
    expect(reply.status, JSON.stringify(reply.body)).toBe(200);
    expect(reply.body).toMatchObject({ phase: "idle", reason: null, pose: s.scene.robot, moves: 0 });
    expect(s.world().pose()).toMatchObject({ ...s.scene.robot, x: s.scene.robot.col + 0.5 });
    expect(s.world().isMoving()).toBe(false);
    await s.t.runUntil(() => s.now()?.conditions.sonar1 === 0.5, { what: "sonar1 seeing the robot again" });
  };

  /** every tile the cleaner believes (or saved) to be an obstacle really holds one (sim ground truth) */
  const noPhantoms = (s: RequirementSystem, rows: readonly string[]) => {
    const truth = s.truth();
    const phantoms = tilesWith(rows, "x", (c, r) => !truth.blocked(c, r));
    expect(phantoms, "obstacles in the map that are not in the room").toEqual([]);
    const bumps = s.rec.logged(/^bumped into /).map((l) => l.data as { col: number; row: number });
    expect(bumps.filter((b) => !truth.blocked(b.col, b.row))).toEqual([]);
  };

  const savedMap = async (s: RequirementSystem) =>
    SavedMapSchema.parse(JSON.parse(await readFile(path.join(s.t.mapsDir, `${s.scene.name}.json`), "utf8")));

  // two whole runs each: minutes on a slow, busy machine (virtual time, so no result depends on it)
  const TWO_RUNS_MS = 240_000;

  it(
    "START → done → carry back → START → done again: two runs in the history, no restart",
    async () => {
      const sys = await boot({ scene: publicScene("fixed-8x8") });
      await sys.ready();
      const first = await sys.runToEnd();
      expect(first.phase, first.message ?? "").toBe("done");
      expect(first.pose).toEqual({ ...sys.scene.end, facing: first.pose.facing });
      // at the end-point, START is refused, with the reason beside the last outcome, which stays
      const refused = await sys.command("start");
      expect(refused.status).toBe(409);
      await sys.t.runUntil(() => sys.now()?.refusal != null, { what: "the refusal in the state" });
      expect(sys.now()).toMatchObject({ phase: "done", message: first.message });

      await expectAtStart(sys, await carryBack(sys));
      expect(sys.now()?.refusal ?? null).toBeNull();
      const second = await sys.runToEnd();
      expect(second.phase, second.message ?? "").toBe("done");
      expect(sys.truth().cleaned).toBe(sys.truth().reachable.count);
      noPhantoms(sys, second.map);

      const history = await sys.t.api.json<HistoryReply>("GET", "/api/history");
      expect(history.body.runs.map((r) => r.outcome)).toEqual(["done", "done"]);
    },
    TWO_RUNS_MS,
  );

  it(
    "STOP mid-room → carry back → START → done: every reachable tile visited, the saved map is the real obstacles",
    async () => {
      const sys = await boot({ scene: publicScene("fixed-8x8") });
      await sys.ready();
      expect((await sys.command("start")).status).toBe(202);
      await sys.untilPhase("cleaning");
      await sys.t.runFor(7130); // mid-move, part-way between two tiles
      expect((await sys.command("stop")).status).toBe(202);
      await sys.untilPhase("stopped");
      await sys.t.runFor(1000);
      const { x, y } = sys.world().pose();
      expect(x !== 0.5 || y !== 0.5).toBe(true);
      expect(existsSync(path.join(sys.t.mapsDir, "fixed-8x8.json"))).toBe(false);

      await expectAtStart(sys, await carryBack(sys));
      // the carry-back started the room over: only the start tile is visited (ground truth of this run alone)
      expect(sys.truth().cleaned).toBe(1);
      const end = await sys.runToEnd();
      expect(end.phase, end.message ?? "").toBe("done");
      const truth = sys.truth();
      expect(truth.cleaned).toBe(truth.reachable.count);
      const saved = await savedMap(sys);
      const real = tilesWith(saved.cells, "0", (c, r) => truth.blocked(c, r));
      expect(real, "real obstacle tiles missing from the map").toEqual([]);
      noPhantoms(sys, saved.cells);
      expect(tilesWith(saved.cells, "x").length).toBe(8);
    },
    TWO_RUNS_MS,
  );

  it(
    "a robot pushed about by a 2018 TCP client, then carried back, cleans without a single phantom obstacle",
    async () => {
      const sys = await boot({ scene: publicScene("fixed-8x8") });
      await sys.ready();
      expect((await sys.runToEnd()).phase).toBe("done"); // the cleaner now believes it is on the end-point
      const { client, send } = await legacyClient(sys);
      try {
        const end = sys.world().pose();
        // the end-point is the room's bottom-right corner: turn to face into the room (n or w), whichever
        // way the run ended facing
        const turn = end.facing === "s" || end.facing === "w" ? "turnRight" : "turnLeft";
        await send(`;{"type":"${turn}","arg":300};`);
        await sys.t.runUntil(() => sys.world().pose().facing !== end.facing, {
          what: "the 2018 client's turn",
        });
        await send(';{"type":"moveForward","arg":1300};');
        await sys.t.runUntil(() => sys.world().isMoving(), { what: "the 2018 client's push" });
        await sys.t.runFor(2000);
      } finally {
        await client.drainAndClose();
      }
      expect(sys.world().pose()).not.toMatchObject({ col: 7, row: 7 });

      await expectAtStart(sys, await carryBack(sys));
      const end = await sys.runToEnd();
      expect(end.phase, end.message ?? "").toBe("done");
      noPhantoms(sys, end.map);
      noPhantoms(sys, (await savedMap(sys)).cells);
      expect(sys.truth().cleaned).toBe(sys.truth().reachable.count);
    },
    TWO_RUNS_MS,
  );

  it("refuses a carry-back while the robot cleans (409, the run goes on), and after STOP carries it back", async () => {
    const sys = await boot({ scene: publicScene("fixed-8x8") });
    await sys.ready();
    expect((await sys.command("start")).status).toBe(202);
    await sys.untilPhase("cleaning");
    await sys.t.runFor(2000);
    const refused = await carryBack(sys);
    expect(refused).toEqual({ status: 409, body: { error: "the robot is cleaning: press STOP first" } });
    const moves = sys.rec.driving.length;
    await sys.t.runFor(2000);
    expect(sys.now()?.phase).toBe("cleaning");
    expect(sys.rec.driving.length).toBeGreaterThan(moves);
    expect((await sys.command("stop")).status).toBe(202);
    await sys.untilPhase("stopped");
    await expectAtStart(sys, await carryBack(sys));
  });
});

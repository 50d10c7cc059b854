import { describe, expect, it } from "vitest";
import { ApiClient } from "../helpers/ApiClient.js";
import { reqScene, systemPerTest, type RequirementSystem } from "./support.js";

/**
 * R-Start: start cleaning only on START from an authenticated console user, and only if sonar1 detects the
 * robot at the start-point (within START_DISTANCE tiles). A refused START changes nothing: the robot never
 * moves (sim ground truth) and no move is ever sent.
 */
describe("R-Start", () => {
  const boot = systemPerTest();

  const staysPut = async (s: RequirementSystem) => {
    const before = s.world().pose();
    await s.t.runFor(5000);
    expect(s.world().pose()).toEqual(before);
    expect(s.world().isMoving()).toBe(false);
    expect(s.rec.moves).toEqual([]);
    expect(s.now()?.phase).toBe("idle");
  };

  it("starts on a logged-in user's START with the robot at the start point, and the robot cleans", async () => {
    const sys = await boot();
    await sys.ready();
    expect(sys.now()?.conditions.sonar1).toBe(0.5);
    const start = await sys.command("start");
    expect(start).toEqual({ status: 202, body: { accepted: true } });
    const cleaning = await sys.untilPhase("cleaning");
    expect(cleaning.user).toBe("admin");
    expect(sys.rec.cmds).toMatchObject([{ cmd: "start", user: "admin" }]);
    await sys.t.runFor(3000);
    expect(sys.rec.driving.length).toBeGreaterThan(2);
    expect(sys.world().pose().row).toBeGreaterThan(0); // it really drove (down the first lane)
    expect(sys.now()?.phase).toBe("cleaning");
  });

  it("refuses a START from someone not logged in, or without the CSRF token: nothing reaches the cleaner", async () => {
    const sys = await boot();
    await sys.ready();
    const stranger = new ApiClient(sys.t.system.url);
    expect((await stranger.request("POST", "/api/robots/ddr/start")).status).toBe(401);
    const noToken = new ApiClient(sys.t.system.url);
    expect((await noToken.login("admin", "test-password-1")).status).toBe(200);
    noToken.csrfToken = "";
    expect((await noToken.request("POST", "/api/robots/ddr/start")).status).toBe(403);
    await sys.t.settle();
    expect(sys.rec.cmds).toEqual([]);
    await staysPut(sys);
  });

  it("refuses a START when sonar1 does not see the robot, with the reason", async () => {
    const sys = await boot({ scene: reqScene("away-from-start-5x5") });
    await sys.t.runUntil(() => sys?.now()?.robotConnected === true && sys.now()?.conditions.clock !== null);
    expect(sys.now()?.conditions.sonar1).toBeNull();
    const start = await sys.command("start");
    expect(start).toEqual({
      status: 409,
      body: { accepted: false, reason: "the robot is not at the start point: sonar1 does not see it" },
    });
    await staysPut(sys);
    expect(sys.world().pose()).toMatchObject({ col: 3, row: 2 });
    expect(sys.now()?.refusal?.reasons).toEqual([
      "the robot is not at the start point: sonar1 does not see it",
    ]);
    expect(sys.now()?.message).toBeNull();
  });

  it("refuses a START when sonar1 sees the robot farther than START_DISTANCE, and accepts it within", async () => {
    {
      // refused first, in a system of its own
      const sys = await boot({ scene: reqScene("far-in-beam-5x5") });
      await sys.ready();
      expect(sys.now()?.conditions.sonar1).toBe(3.5);
      const start = await sys.command("start");
      expect(start).toEqual({
        status: 409,
        body: {
          accepted: false,
          reason: "the robot is not at the start point: sonar1 sees it 3.5 tiles away, more than 1",
        },
      });
      await staysPut(sys);
      await sys.stop();
    }

    const sys = await boot({ scene: reqScene("far-in-beam-5x5"), startDistance: 4 });
    await sys.ready();
    expect((await sys.command("start")).status).toBe(202);
    await sys.untilPhase("cleaning");
    await sys.t.runFor(2000);
    expect(sys.rec.driving.length).toBeGreaterThan(0);
    expect(sys.world().pose()).not.toMatchObject({ col: 0, row: 3, facing: "n" });
  });
});

import { mkdtemp, rm } from "node:fs/promises";
import os from "node:os";
import path from "node:path";
import { afterEach, describe, expect, it } from "vitest";
import type { MqttBroker } from "../../../server/broker/MqttBroker.js";
import type { System } from "../../../server/system.js";
import type { Cmd, CmdReply } from "../../../shared/messages.js";
import type { RunFile } from "../../../shared/runFile.js";
import { topics } from "../../../shared/topics.js";
import { eventually } from "../../helpers/eventually.js";
import type { MqttLinkProxy } from "../../helpers/MqttLinkProxy.js";
import { startOnExternalBroker } from "./faultSupport.js";

/** The console's and the cleaner's wall clock: the components' virtual clock, from a real-looking date. */
const WALL_START = Date.UTC(2026, 0, 15, 9, 0, 0);

/**
 * A START that reaches the cleaner after the console has answered 504 must not start the robot: the person
 * was told nothing happened. Two ways it came late: the console's MQTT client sent it again after a
 * reconnect (it had not been acknowledged when the link dropped), and the cleaner's own link stalled with it
 * on the way. The whole system runs on a real broker behind a proxy that stalls or cuts one client's link.
 */
describe("fault: a command that comes late", () => {
  let broker: MqttBroker | undefined;
  let proxy: MqttLinkProxy | undefined;
  let system: System | undefined;
  let root: string | undefined;
  afterEach(async () => {
    await system?.stop();
    await proxy?.stop();
    await broker?.stop();
    if (root) await rm(root, { recursive: true, force: true });
    broker = proxy = system = root = undefined;
  });

  async function startBehindProxy() {
    root = await mkdtemp(path.join(os.tmpdir(), "ddr-command-late-"));
    const started = await startOnExternalBroker(root, { proxy: true, wallStart: WALL_START });
    ({ broker, system } = started);
    const link = started.proxy;
    if (!link) throw new Error("no proxy");
    proxy = link;
    const cmds: Cmd[] = [];
    const replies: CmdReply[] = [];
    await started.bus.subscribe(topics.cmd("ddr"), (c) => cmds.push(c));
    await started.bus.subscribe(topics.cmdReply("ddr"), (r) => replies.push(r));
    return { ...started, link, cmds, replies };
  }

  it("a START not yet acknowledged when the console's link drops is never sent again after the 504", async () => {
    const { broker, link, driver, rec, cmds, api } = await startBehindProxy();
    await driver.settle();
    const stalled = link.hold("ddr-console-", "toBroker");
    const pressed = api.json<{ error: string }>("POST", "/api/robots/ddr/start");
    await eventually(() => stalled.topics.includes(topics.cmd("ddr")), "the START on its way");
    const clients = broker.clientCount();
    stalled.cut();
    await eventually(() => broker.clientCount() < clients, "the broker to see the console gone");
    await driver.runFor(6000);

    const presence = rec.presence.length;
    link.unblock("ddr-console-");
    const answered = await pressed;
    expect(answered.status).toBe(504);
    // mqtt.js says "connect" only once it has sent again what was not acknowledged: the console's presence
    // comes after any START it sent again, on the recorder's one connection
    await eventually(
      () => rec.onlineSince(presence).has(topics.housePresence("console")),
      "the console back online",
    );
    // before, mqtt.js sent the START again on reconnect, and the robot started long after the 504
    expect(cmds).toEqual([]);
    await driver.runFor(3000);
    expect(rec.state?.phase).toBe("idle");
    expect(rec.moves).toHaveLength(0);
  });

  it("a START held up on the cleaner's link until after the 504 is refused, answered and logged", async () => {
    const { link, driver, rec, cmds, replies, api, wallClock } = await startBehindProxy();
    await driver.settle();
    const stalled = link.hold("ddr-cleaner-ddr-", "toClient");
    const pressedAt = wallClock.now();
    const pressed = api.json<{ error: string }>("POST", "/api/robots/ddr/start");
    await eventually(() => stalled.topics.includes(topics.cmd("ddr")), "the START held up");
    await driver.runFor(6000);
    expect((await pressed).status).toBe(504);

    stalled.release();
    await driver.runUntil(() => replies.length > 0, { what: "the cleaner's answer", maxSimMs: 10_000 });
    const [cmd] = cmds;
    // before, the cleaner started the robot 6 s after its user was told it had not answered
    expect(replies).toEqual([
      {
        id: cmd?.id,
        ok: false,
        reason:
          "command is 6 s old; commands older than 4 s are refused (the console stops waiting for an answer after 5 s)",
      },
    ]);
    expect(rec.logs.map((l) => l.message)).toContain(`START from admin refused: ${replies[0]?.reason ?? ""}`);
    await driver.runFor(3000);
    expect(rec.state?.phase).toBe("idle");
    expect(rec.moves).toHaveLength(0);
    expect(cmd?.ts).toBe(pressedAt); // the console's wall clock as it sent it
  });

  it("a room switch held up on the cleaner's link until after the 504 is refused: the room stays", async () => {
    const { link, driver, rec, replies, api } = await startBehindProxy();
    await driver.settle();
    const stalled = link.hold("ddr-cleaner-ddr-", "toClient");
    const asked = api.json("PUT", "/api/robots/ddr/room", { room: "empty-8x8" });
    await eventually(() => stalled.topics.includes(topics.roomCmd("ddr")), "the room switch held up");
    await driver.runFor(6000);
    expect((await asked).status).toBe(504);

    stalled.release();
    await driver.runUntil(() => replies.length > 0, { what: "the cleaner's answer", maxSimMs: 10_000 });
    // before, the room switched 6 s after the admin was told the cleaner had not answered
    expect(replies[0]?.reason).toBe(
      "command is 6 s old; commands older than 4 s are refused (the console stops waiting for an answer after 5 s)",
    );
    await driver.runFor(1000);
    expect(rec.state?.room).toBe("room-4x4");
  });

  it("a STOP that comes late mid-run is refused: the run goes on, and its recording shows no stop", async () => {
    const { driver, rec, bus, replies, api, wallClock } = await startBehindProxy();
    const pressed = api.json("POST", "/api/robots/ddr/start");
    await driver.runUntil(() => rec.state?.phase === "cleaning", { what: "cleaning" });
    expect((await pressed).status).toBe(202);
    await driver.runFor(2000);
    // as the broker would deliver a STOP it kept for a cleaner that was away 6 s
    const late: Cmd = { cmd: "stop", id: "late-stop", user: "admin", ts: wallClock.now() - 6000 };
    await bus.publish(topics.cmd("ddr"), late);
    await driver.runUntil(() => replies.some((r) => r.id === late.id), { what: "the late STOP's answer" });
    expect(replies.find((r) => r.id === late.id)?.ok).toBe(false);
    expect(rec.state?.phase).toBe("cleaning");
    await driver.runUntil(() => rec.state?.phase === "done", { what: "done", maxSimMs: 600_000 });

    type Runs = { runs: Array<{ id: string; outcome: string; recorded: boolean }> };
    const history = async () => (await api.json<Runs>("GET", "/api/history?robot=ddr")).body.runs;
    await eventually(async () => (await history())[0]?.recorded === true, "the run's recording kept");
    const [run] = await history();
    expect(run?.outcome).toBe("done");
    const file = await api.json<RunFile>("GET", `/api/history/${run?.id ?? ""}/recording`);
    // before, the run recorder put the STOP the cleaner refused on the timeline, as if the run had stopped there
    expect(file.body.timeline.filter((e) => e.type === "stop")).toEqual([]);
    const verify = await api.json("POST", `/api/recordings/${run?.id ?? ""}/verify`);
    expect(verify.body).toEqual({ ok: true });
  });
});

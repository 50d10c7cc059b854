import net from "node:net";
import { afterEach, beforeEach, describe, expect, it, vi } from "vitest";
import { VirtualClock } from "../../../shared/clock.js";
import { silentLogger } from "../../../shared/logger.js";
import { parseScene } from "../../../shared/scene.js";
import { encodeCommand } from "../../../shared/protocol/commands.js";
import { SimRunner } from "../../../sim/SimRunner.js";
import { SimTcpServer } from "../../../sim/SimTcpServer.js";
import { World } from "../../../sim/World.js";
import { eventually } from "../../helpers/eventually.js";
import { SimTestClient } from "./SimTestClient.js";

const scene = parseScene({
  name: "room",
  room: { cols: 8, rows: 8 },
  robot: { col: 0, row: 0, facing: "s" },
});

let clock: VirtualClock;
let runner: SimRunner;
let server: SimTcpServer;
let port: number;
let clients: SimTestClient[];
let commandSpy: { mock: { calls: unknown[][] } };

beforeEach(async () => {
  clock = new VirtualClock(0);
  runner = new SimRunner({ world: new World(scene), clock });
  commandSpy = vi.spyOn(runner, "command");
  server = new SimTcpServer({ runner, port: 0, logger: silentLogger });
  runner.start();
  port = await server.start();
  clients = [];
});

afterEach(async () => {
  for (const c of clients) c.close();
  await server.stop();
  runner.stop();
});

async function connect(): Promise<SimTestClient> {
  const c = await SimTestClient.connect(port);
  clients.push(c);
  await c.waitFor("webpage-ready");
  return c;
}

/** The server has handed `n` commands to the runner (so virtual time may move on). */
const commandsReach = (n: number) => eventually(() => commandSpy.mock.calls.length >= n, `${n} commands`);

describe("SimTcpServer", () => {
  it("greets a client with webpage-ready, then the sonars that see the robot", async () => {
    const c = await connect();
    await c.waitFor("sonar-activated");
    expect(c.frames).toEqual([
      { type: "webpage-ready", arg: {} },
      { type: "sonar-activated", arg: { sonarName: "sonar1", distance: 0.5, axis: "y" } },
    ]);
  });

  it("reassembles a command sent byte by byte, and move-done carries its id", async () => {
    const c = await connect();
    await c.sendByteByByte(encodeCommand({ type: "moveForward", arg: 500, id: 41 }));
    await commandsReach(1);
    clock.advance(1000);
    expect(await c.waitFor("move-done")).toEqual({ type: "move-done", arg: { id: 41, move: "moveForward" } });
    expect(runner.world.pose()).toMatchObject({ x: 0.5, y: 1.5 });
  });

  it("serves two clients from 127.0.0.1 at once: every event to both, a refusal only to its sender", async () => {
    const a = await connect();
    const b = await connect();
    await a.send(encodeCommand({ type: "moveForward", arg: 1000, id: 1 }));
    await commandsReach(1);
    clock.advance(600);
    await b.send(encodeCommand({ type: "turnLeft", arg: 300, id: 2 })); // refused: the robot is moving
    await commandsReach(2);
    clock.advance(2000);
    await a.waitFor("move-done", (f) => f.arg.id === 1);
    await b.waitFor("move-done", (f) => f.arg.id === 1);
    expect(a.frames.length).toBeGreaterThan(8);
    expect(b.frames.filter((f) => f.type !== "error")).toEqual(a.frames);
    expect(b.of("error")).toEqual([
      { type: "error", arg: { reason: expect.stringMatching(/^turnLeft ignored/) as unknown, id: 2 } },
    ]);
    expect(a.of("error")).toEqual([]);
    expect(a.of("move-done")).toEqual([{ type: "move-done", arg: { id: 1, move: "moveForward" } }]);
  });

  it("answers malformed JSON, an unknown type and a bad arg with an error to the sender, and keeps serving", async () => {
    const c = await connect();
    const other = await connect();
    await c.send(';{"type":"moveForward",;\n');
    await c.send(encodeCommand({ type: "fly" } as never));
    await c.send(';{"type":"moveForward","arg":"far","id":7};\n');
    await eventually(() => c.of("error").length === 3, "three errors");
    expect(c.of("error").map((f) => f.arg)).toEqual([
      { reason: expect.stringMatching(/^not valid JSON/) as unknown },
      { reason: 'unknown type "fly" (expected moveForward, moveBackward, turnLeft, turnRight or alarm)' },
      { reason: "moveForward: arg: must be a number (ms, < 0 for until a collision)", id: 7 },
    ]);
    await c.send(encodeCommand({ type: "moveForward", arg: 250, id: 8 }));
    await commandsReach(1);
    clock.advance(500);
    await c.waitFor("move-done", (f) => f.arg.id === 8);
    await other.waitFor("move-done", (f) => f.arg.id === 8);
    expect(other.of("error")).toEqual([]);
  });

  it("moves with arg < 0 until a collision, which names the object, the id and the elapsed time", async () => {
    const c = await connect();
    await c.send(encodeCommand({ type: "moveForward", arg: -1, id: 5 }));
    await commandsReach(1);
    clock.advance(10_000);
    expect(await c.waitFor("collision")).toEqual({
      type: "collision",
      arg: { objectName: "floor-border", id: 5, elapsedMs: 3500 },
    });
    expect(c.of("move-done")).toEqual([]);
  });

  it("stops the robot on alarm", async () => {
    const c = await connect();
    await c.send(encodeCommand({ type: "moveForward", arg: -1, id: 1 }));
    await commandsReach(1);
    clock.advance(500);
    await c.send(';{"type":"alarm","arg":1000,"id":2};\n');
    await commandsReach(2);
    clock.advance(5000);
    await c.waitFor("move-done", (f) => f.arg.id === 2);
    expect(c.of("move-done")).toEqual([
      { type: "move-done", arg: { id: 1, move: "moveForward", interrupted: "halt", elapsedMs: 500 } },
      { type: "move-done", arg: { id: 2, move: "alarm" } },
    ]);
    expect(c.of("collision")).toEqual([]);
    expect(runner.world.pose().y).toBe(1.5);
  });

  it("ignores a turn during a turn with an error event, and finishes the first turn", async () => {
    const c = await connect();
    await c.send(
      encodeCommand({ type: "turnRight", arg: 1000, id: 1 }) + encodeCommand({ type: "turnLeft", id: 2 }),
    );
    await commandsReach(2);
    const refusal = await c.waitFor("error");
    expect(refusal.arg).toEqual({ reason: "turnLeft ignored: a turn (turnRight) is running", id: 2 });
    clock.advance(1000);
    await c.waitFor("move-done", (f) => f.arg.id === 1);
    expect(runner.world.pose().facing).toBe("w");
  });

  it("stop() closes every client socket and the listener", async () => {
    const a = await connect();
    const b = await connect();
    expect(server.clientCount()).toBe(2);
    await server.stop();
    await eventually(() => a.closed && b.closed, "both sockets closed");
    expect(server.clientCount()).toBe(0);
    const refused = await new Promise<string>((resolve) => {
      const s = net.createConnection({ host: "127.0.0.1", port });
      s.once("connect", () => {
        s.destroy();
        resolve("connected");
      });
      s.once("error", (err: NodeJS.ErrnoException) => resolve(err.code ?? "error"));
    });
    expect(refused).toBe("ECONNREFUSED");
  });
});

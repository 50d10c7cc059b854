import net from "node:net";
import { afterEach, describe, expect, it } from "vitest";
import { VirtualClock } from "../../../shared/clock.js";
import { silentLogger } from "../../../shared/logger.js";
import { encodeCommand } from "../../../shared/protocol/commands.js";
import type { Scene } from "../../../shared/scene.js";
import { loadSceneFile } from "../../../sim/sceneLoader.js";
import { SimRunner } from "../../../sim/SimRunner.js";
import { SimTcpServer } from "../../../sim/SimTcpServer.js";
import { World } from "../../../sim/World.js";
import { eventually } from "../../helpers/eventually.js";
import { SimTestClient } from "./SimTestClient.js";

/**
 * The two dialects of the sim's port (ARCHITECTURE.md §4), over real TCP on a random port, against the real
 * server. The 2018 side replays what the course's clients did, from the protocol facts of
 * spec/virtual-robot-2018.md §1.2–1.4: they never say hello, write `;json;` and a newline (the Java clients'
 * println), and read line by line, taking what stands between a line's first two `;`
 * (`readLine().split(";")[1]`). The modern side is SimTestClient, which opens with a hello as the robot
 * adapter does.
 */

interface Frame2018 {
  type: string;
  arg: Record<string, unknown>;
}

/** A client as the 2018 course wrote them; `at` is the virtual time by which each frame had arrived. */
class Client2018 {
  readonly lines: string[] = [];
  readonly frames: Array<Frame2018 & { at: number }> = [];
  private rest = "";

  private constructor(
    private readonly socket: net.Socket,
    private readonly clock: VirtualClock,
  ) {
    socket.setEncoding("utf8");
    socket.on("data", (chunk: string) => {
      this.rest += chunk;
      for (let i = this.rest.indexOf("\n"); i >= 0; i = this.rest.indexOf("\n")) {
        const line = this.rest.slice(0, i);
        this.rest = this.rest.slice(i + 1);
        this.lines.push(line);
        const frame = JSON.parse(line.split(";")[1] ?? "") as Frame2018;
        this.frames.push({ ...frame, at: this.clock.now() });
      }
    });
  }

  static connect(port: number, clock: VirtualClock): Promise<Client2018> {
    return new Promise((resolve, reject) => {
      const socket = net.createConnection({ host: "127.0.0.1", port });
      socket.once("error", reject);
      socket.once("connect", () => resolve(new Client2018(socket, clock)));
    });
  }

  send(command: object): void {
    this.sendRaw(`;${JSON.stringify(command)};\n`);
  }

  sendRaw(text: string): void {
    this.socket.write(text);
  }

  /** The frames of one type, without the arrival time. */
  of(type: string): Frame2018[] {
    return this.frames.filter((f) => f.type === type).map(({ type: t, arg }) => ({ type: t, arg }));
  }

  errors(): string[] {
    return this.of("error").map((f) => String(f.arg.reason));
  }

  close(): void {
    this.socket.destroy();
  }
}

let clock: VirtualClock;
let runner: SimRunner;
let server: SimTcpServer;
let port: number;
let closers: Array<() => void> = [];
let probes = 0;

async function boot(sceneFile: string): Promise<Scene> {
  const scene = await loadSceneFile(sceneFile);
  clock = new VirtualClock(0);
  runner = new SimRunner({ world: new World(scene), clock });
  server = new SimTcpServer({ runner, port: 0, logger: silentLogger });
  runner.start();
  port = await server.start();
  return scene;
}

afterEach(async () => {
  for (const close of closers) close();
  closers = [];
  await server.stop();
  runner.stop();
});

async function client2018(): Promise<Client2018> {
  const c = await Client2018.connect(port, clock);
  closers.push(() => c.close());
  await eventually(() => c.frames.length > 0, "webpage-ready");
  return c;
}

async function modern(): Promise<SimTestClient> {
  const c = await SimTestClient.connect(port);
  closers.push(() => c.close());
  await c.waitFor("webpage-ready");
  return c;
}

/**
 * Every frame the server wrote to these clients so far has arrived: each sends an unknown command with a
 * marker and waits for its error, which the server writes after everything before it (one socket, in order).
 */
async function sync(...clients: Array<Client2018 | SimTestClient>): Promise<void> {
  for (const c of clients) {
    const marker = `probe-${++probes}`;
    if (c instanceof Client2018) {
      c.send({ type: marker });
      await eventually(() => c.errors().some((e) => e.includes(marker)), marker);
    } else {
      await c.send(`;${JSON.stringify({ type: marker })};`);
      await c.waitFor("error", (f) => f.arg.reason.includes(marker));
    }
  }
}

/** Drop the probes' own errors. */
const real = (errors: string[]) => errors.filter((e) => !e.includes('"probe-'));

/** Run the virtual clock for `ms` in 100 ms steps, every client caught up after each. */
async function run(ms: number, ...clients: Array<Client2018 | SimTestClient>): Promise<void> {
  for (let t = 0; t < ms; t += 100) {
    clock.advance(100);
    await sync(...clients);
  }
}

const TYPES_2018 = ["webpage-ready", "sonar-activated", "collision", "error"];
const EXAMPLE = "sim/scenes/legacy/example-2018.js"; // spec §1.5: sonar-1 looks left along the start's row
const BR = "sim/scenes/legacy/br-2018.js"; // spec §1.6: sonar1 looks down the start's column

describe("a 2018 client (never says hello)", () => {
  it.each([
    // sonar-1 at x = 12.8 tiles looking west, the robot's centre at 8.5: 4.3 tiles, +10.75 world units
    [EXAMPLE, { sonarName: "sonar-1", distance: 10, axis: "x" }],
    // sonar1 at y = 0.5 looking south, the robot's centre at 2.5: 2 tiles, −5 world units
    [BR, { sonarName: "sonar1", distance: -5, axis: "y" }],
  ])(
    "%s: webpage-ready, then the robot at rest reported every 0.8 s, 2018 name, signed world units",
    async (file, sonar) => {
      await boot(file);
      const c = await client2018();
      await run(4000, c);
      expect(c.lines[0]).toBe(';{"type":"webpage-ready","arg":{}};');
      expect(c.lines[1]).toBe(`;${JSON.stringify({ type: "sonar-activated", arg: sonar })};`);
      const reports = c.frames.filter((f) => f.type === "sonar-activated");
      expect(reports.map((f) => f.at)).toEqual([0, 800, 1600, 2400, 3200, 4000]);
      for (const r of reports) expect(r.arg).toEqual(sonar);
      expect(new Set(c.frames.map((f) => f.type))).toEqual(
        new Set(["webpage-ready", "sonar-activated", "error"]),
      );
      expect(real(c.errors())).toEqual([]);
    },
  );

  it("moveForward without arg runs until something is hit; collisions name it, nothing else; sonar ≤ 1 per 0.8 s", async () => {
    await boot(EXAMPLE);
    const c = await client2018();
    c.send({ type: "turnRight", arg: 300 });
    await run(400, c);
    c.send({ type: "moveForward" }); // 2018: `undefined >= 0` is false, so: until a collision
    await run(5000, c);
    expect(c.of("collision")).toEqual([{ type: "collision", arg: { objectName: "floor-border" } }]);
    expect(runner.world.pose()).toMatchObject({ x: 15.5, y: 12.5, facing: "e" });
    for (const f of c.frames) expect(TYPES_2018).toContain(f.type);
    expect(real(c.errors())).toEqual([]);
    // heading for sonar-1 and past it: reports 0.8 s apart, in whole world units, closer each time
    const reports = c.frames.filter((f) => f.type === "sonar-activated");
    const times = reports.map((f) => f.at);
    expect(times.slice(0, 3)).toEqual([0, 800, 1600]);
    for (let i = 1; i < times.length; i++)
      expect((times[i] ?? 0) - (times[i - 1] ?? 0)).toBeGreaterThanOrEqual(800);
    const distances = reports.map((f) => f.arg.distance as number);
    for (const d of distances) expect(Number.isInteger(d)).toBe(true);
    expect(distances[0]).toBe(10);
    for (let i = 1; i < distances.length; i++) expect(distances[i] ?? 0).toBeLessThan(distances[i - 1] ?? 0);
    // once past the sonar (x > 12.8, 2.2 s into the move) it is silent, as the 2018 one said nothing on leaving
    expect(Math.max(...times)).toBeLessThanOrEqual(400 + 2200);
  });

  it("a turn sent while a move runs is carried out: the robot goes on in its new facing", async () => {
    await boot(EXAMPLE);
    const c = await client2018();
    c.send({ type: "moveForward", arg: -1 }); // north, from (8.5, 12.5)
    await run(500, c);
    c.send({ type: "turnRight", arg: 300 }); // refused in the modern dialect
    await run(5000, c);
    expect(real(c.errors())).toEqual([]);
    // 0.8 s north at 2 tiles/s (the turn's 0.3 s too: 2018 kept moving while it turned), then east to the edge
    expect(runner.world.pose()).toMatchObject({ x: 15.5, y: 10.9, facing: "e" });
    expect(c.of("collision")).toEqual([{ type: "collision", arg: { objectName: "floor-border" } }]);
  });

  it("alarm (with the course's ignored arg) stops a move; a move with arg runs that many ms", async () => {
    await boot(EXAMPLE);
    const c = await client2018();
    c.send({ type: "moveForward", arg: 300 });
    await run(1000, c);
    expect(runner.world.pose()).toMatchObject({ x: 8.5, y: 11.9 });
    c.send({ type: "moveBackward" });
    await run(200, c);
    c.send({ type: "alarm", arg: 1000 });
    await run(1000, c);
    expect(runner.world.pose()).toMatchObject({ x: 8.5, y: 12.3 });
    expect(runner.world.isMoving()).toBe(false);
    expect(c.of("collision")).toEqual([]);
    expect(real(c.errors())).toEqual([]);
  });

  it("a hello that is not the first frame, or a wrong one, is refused to the sender; the client stays 2018", async () => {
    await boot(EXAMPLE);
    const late = await client2018();
    const wrong = await client2018();
    wrong.send({ type: "hello", arg: { protocol: "ddr-cleaner", version: 2 } });
    late.send({ type: "alarm" });
    late.send({ type: "hello", arg: { protocol: "ddr-cleaner", version: 1 } });
    await sync(late, wrong);
    expect(real(wrong.errors())).toEqual(["hello: arg.version: must be 1"]);
    expect(real(late.errors())).toEqual([
      "hello: must be the connection's first frame (this one speaks the 2018 protocol)",
    ]);
    expect(late.of("sonar-activated")[0]).toEqual({
      type: "sonar-activated",
      arg: { sonarName: "sonar-1", distance: 10, axis: "x" },
    });
    wrong.send({ type: "moveForward" }); // the 2018 rule: until a collision (north, into the ball's lane)
    await run(7000, late, wrong);
    expect(runner.world.isMoving()).toBe(false);
    for (const c of [late, wrong]) {
      expect(c.of("collision")).toEqual([{ type: "collision", arg: { objectName: "moving-obstacle-1" } }]);
      for (const f of c.frames) expect(TYPES_2018).toContain(f.type);
    }
  });
});

describe("a modern client (opens with a hello)", () => {
  it("gets today's protocol: tile units, the scene's sonar names, every change, move-done with its id", async () => {
    await boot(EXAMPLE);
    const c = await modern();
    // until its hello was read it was a 2018 client like any other, and the adapter skips what it heard then
    expect(c.beforeHello).toEqual([
      { type: "webpage-ready", arg: {} },
      { type: "sonar-activated", arg: { sonarName: "sonar-1", distance: 10, axis: "x" } },
    ]);
    expect(c.frames).toEqual([
      { type: "webpage-ready", arg: {} },
      { type: "sonar-activated", arg: { sonarName: "sonar1", distance: 4.3, axis: "x" } },
    ]);
    c.frames.length = 0;
    await c.send(encodeCommand({ type: "turnRight", arg: 300, id: 1 }));
    await run(400, c);
    await c.send(encodeCommand({ type: "moveForward", arg: 1000, id: 2 }));
    await run(1500, c);
    const sonars = c.of("sonar-activated");
    expect(sonars[0]?.arg).toEqual({ sonarName: "sonar1", distance: 4.3, axis: "x" }); // at rest after the turn
    expect(sonars.length).toBeGreaterThanOrEqual(10); // every 100 ms while the distance changes
    expect(sonars.at(-1)?.arg).toEqual({ sonarName: "sonar1", distance: 2.3, axis: "x" });
    expect(c.of("move-done").map((f) => f.arg)).toEqual([
      { id: 1, move: "turnRight" },
      { id: 2, move: "moveForward" },
    ]);
  });

  it("keeps the modern rules: a move needs its arg, a turn while moving is ignored, both answered to it alone", async () => {
    await boot(EXAMPLE);
    const c = await modern();
    const old = await client2018();
    await c.send(';{"type":"moveForward","id":3};');
    await c.send(encodeCommand({ type: "moveForward", arg: -1, id: 4 }));
    await run(500, c, old);
    await c.send(encodeCommand({ type: "turnRight", arg: 300, id: 5 }));
    await run(200, c, old);
    const errors = c.of("error").filter((f) => !f.arg.reason.includes('"probe-'));
    expect(errors.map((f) => f.arg)).toEqual([
      { reason: "moveForward: arg: is required", id: 3 },
      { reason: "turnRight ignored: the robot is moving (forward); a turn needs it at rest", id: 5 },
    ]);
    expect(real(old.errors())).toEqual([]);
    expect(runner.world.pose().facing).toBe("n");
  });
});

describe("both dialects on one port at once", () => {
  it("each client hears the same run in its own dialect; errors reach only the client that caused them", async () => {
    await boot(EXAMPLE);
    const m = await modern();
    const a = await client2018();
    const b = await client2018();
    await sync(m, a, b);
    m.frames.length = 0;
    a.frames.length = 0;
    b.frames.length = 0;

    a.send({ type: "fly" });
    a.sendRaw(';{"type":"moveForward",;\n');
    await m.send(encodeCommand({ type: "turnRight", arg: 300, id: 7 }));
    await run(400, m, a, b);
    b.send({ type: "moveForward" }); // the 2018 client drives now: east until the border
    await run(4000, m, a, b);

    expect(real(a.errors())).toEqual([
      'unknown type "fly" (expected moveForward, moveBackward, turnLeft, turnRight or alarm)',
      expect.stringMatching(/^not valid JSON/),
    ]);
    expect(real(b.errors())).toEqual([]);
    expect(m.of("error").filter((f) => !f.arg.reason.includes('"probe-'))).toEqual([]);

    // the modern client: the turn's move-done, the 2018 move's collision (no id: it had none), tile sonars
    expect(m.of("move-done").map((f) => f.arg)).toEqual([{ id: 7, move: "turnRight" }]);
    expect(m.of("collision").map((f) => f.arg.objectName)).toEqual(["floor-border"]);
    expect(m.of("sonar-activated").every((f) => f.arg.sonarName === "sonar1")).toBe(true);
    expect(m.of("sonar-deactivated")).toEqual([{ type: "sonar-deactivated", arg: { sonarName: "sonar1" } }]);
    // the 2018 clients: the same collision in the 2018 shape, sonars sampled in world units, nothing modern
    for (const c of [a, b]) {
      expect(c.of("collision")).toEqual([{ type: "collision", arg: { objectName: "floor-border" } }]);
      for (const f of c.frames) expect(TYPES_2018).toContain(f.type);
      const reports = c.of("sonar-activated");
      expect(reports.length).toBeGreaterThan(0);
      expect(reports.length).toBeLessThan(m.of("sonar-activated").length);
      for (const r of reports) expect(r.arg).toMatchObject({ sonarName: "sonar-1", axis: "x" });
    }
    expect(a.of("sonar-activated")).toEqual(b.of("sonar-activated")); // one 0.8 s limit per sonar, as in 2018
  });
});

import fc from "fast-check";
import { afterAll, beforeAll, describe, expect, it, vi, type MockInstance } from "vitest";
import { VirtualClock } from "../../shared/clock.js";
import { rejectedInput } from "../../shared/rejectedInput.js";
import { parseScene } from "../../shared/scene.js";
import { encodeCommand } from "../../shared/protocol/commands.js";
import { FrameDecoder, MAX_FRAME_CHARS } from "../../shared/protocol/FrameCodec.js";
import type { SimFrame } from "../../shared/protocol/frames.js";
import { parseCommand } from "../../sim/parseCommand.js";
import { SimRunner } from "../../sim/SimRunner.js";
import { SimTcpServer } from "../../sim/SimTcpServer.js";
import { World } from "../../sim/World.js";
import { RecordingLogger } from "../helpers/RecordingLogger.js";
import { eventually } from "../helpers/eventually.js";
import { SimTestClient } from "../integration/sim/SimTestClient.js";
import { fuzzParams, fuzzTimeout } from "./fuzzConfig.js";
import { hostileBytes, hostileJson, nearMiss, oddValue } from "./hostile.js";

/**
 * The sim's TCP port (ARCHITECTURE §4: "answers a malformed or unknown message with an error event instead
 * of dying") with a real socket: any bytes, cut into any chunks, get one `error` frame per bad frame, to the
 * sender only, each counted; the world does not change; the connection stays open and the next frame is
 * read as if nothing had happened. Which frames the bytes hold is told by the codec itself (FrameDecoder,
 * unit-tested on its own): the server must agree with it however TCP cuts the stream.
 */
const scene = parseScene({
  name: "fuzz",
  room: { cols: 6, rows: 6 },
  robot: { col: 0, row: 0, facing: "s" },
});

let clock: VirtualClock;
let runner: SimRunner;
let server: SimTcpServer;
let sender: SimTestClient;
let bystander: SimTestClient;
let commands: MockInstance<SimRunner["command"]>;
let initialWorld: unknown;
let probe = 0;
let port: number;

beforeAll(async () => {
  clock = new VirtualClock(0);
  runner = new SimRunner({ world: new World(scene), clock });
  commands = vi.spyOn(runner, "command");
  server = new SimTcpServer({ runner, port: 0, logger: new RecordingLogger() });
  runner.start();
  port = await server.start();
  sender = await SimTestClient.connect(port);
  bystander = await SimTestClient.connect(port);
  await eventually(
    () => sender.of("webpage-ready").length + bystander.of("webpage-ready").length === 2,
    "greetings",
  );
  initialWorld = runner.world.snapshot();
});

afterAll(async () => {
  sender.close();
  bystander.close();
  await server.stop();
  runner.stop();
});

/** The frames `text` holds, as the codec reads them, and how many of them are bad input. */
function badFramesIn(text: string): { bad: number; valid: number } {
  let bad = 0;
  let valid = 0;
  for (const frame of new FrameDecoder().push(text)) {
    if (frame.ok && parseCommand(frame.value).ok) valid++;
    else bad++;
  }
  return { bad, valid };
}

const frame = (v: unknown) => `;${JSON.stringify(v)};`;
const VALID_COMMANDS = [
  { type: "moveForward", arg: 300, id: 4 },
  { type: "turnLeft", arg: 300, id: 5 },
  { type: "moveBackward", arg: -1 },
];

/** Text the way a broken or hostile client writes it. */
const garbage: fc.Arbitrary<Buffer> = fc.oneof(
  hostileBytes,
  hostileJson.map((v) => Buffer.from(frame(v))),
  fc.constantFrom(...VALID_COMMANDS).chain((c) => nearMiss(c).map((m) => Buffer.from(frame(m.doc)))),
  fc.record({ type: fc.string({ maxLength: 30 }), arg: oddValue }).map((c) => Buffer.from(frame(c))),
  fc
    .tuple(fc.constantFrom("moveForward", "moveBackward", "turnLeft", "turnRight"), oddValue, oddValue)
    .map(([type, arg, id]) => Buffer.from(frame({ type, arg, id }))),
  // broken framing: separators missing, doubled, or inside the JSON
  fc
    .tuple(fc.constantFrom(...VALID_COMMANDS), fc.nat(), fc.constantFrom(";", ";;", "\n", "", "{", "}"))
    .map(([c, at, sep]) => {
      const text = JSON.stringify(c);
      const i = at % (text.length + 1);
      return Buffer.from(`${text.slice(0, i)}${sep}${text.slice(i)}`);
    }),
  fc.constantFrom(
    Buffer.from("x".repeat(MAX_FRAME_CHARS + 10)),
    Buffer.from(`;{"type":"moveForward","arg":"${"9".repeat(MAX_FRAME_CHARS)}"};`),
    Buffer.from(";;;;\n\n;;"),
  ),
);

/** Several garbage pieces, cut into TCP writes at random places. */
const writes = fc
  .tuple(fc.array(garbage, { minLength: 1, maxLength: 4 }), fc.array(fc.nat(), { maxLength: 5 }))
  .map(([pieces, cuts]) => {
    const all = Buffer.concat(pieces);
    const at = [...new Set(cuts.map((c) => c % (all.length + 1)))].sort((a, b) => a - b);
    const out: Buffer[] = [];
    let from = 0;
    for (const cut of [...at, all.length]) {
      if (cut > from) out.push(all.subarray(from, cut));
      from = cut;
    }
    return out;
  });

/** The text the server reads: the writes, then the probe frame (which ends an unterminated frame). */
const withProbe = (chunks: Buffer[], marker: string) =>
  Buffer.concat([...chunks, Buffer.from(frame({ type: marker }))]).toString("utf8");

/** One TCP write of raw bytes (SimTestClient.send writes text). */
const writeBytes = (c: SimTestClient, bytes: Buffer) =>
  new Promise<void>((resolve, reject) => c.socket.write(bytes, (err) => (err ? reject(err) : resolve())));

/** Only bad input: a valid command would change the world (the first test's last step sends one). */
const badWrites = writes.filter((w) => badFramesIn(withProbe(w, "fuzz-probe-0")).valid === 0);

const errors = (c: SimTestClient) => c.of("error").map((f: Extract<SimFrame, { type: "error" }>) => f.arg);

describe("sim TCP frames, fuzzed", () => {
  it(
    "any bytes in any chunks: one error per bad frame to the sender, counted; the world unchanged",
    async () => {
      await fc.assert(
        fc.asyncProperty(badWrites, async (chunks) => {
          // The probe is a bad frame too: its error says every byte before it has been read.
          const marker = `fuzz-probe-${++probe}`;
          const markerFrame = frame({ type: marker });
          const expected = badFramesIn(withProbe(chunks, marker));
          const before = { counted: rejectedInput.snapshot().simTcp, errors: sender.of("error").length };
          for (const chunk of chunks) await writeBytes(sender, chunk);
          await sender.send(markerFrame);
          await eventually(
            () => errors(sender).some((e) => e.reason.includes(marker)),
            `the error for ${marker}`,
            15_000,
          );

          const mine = errors(sender).slice(before.errors);
          expect(mine).toHaveLength(expected.bad);
          for (const e of mine) expect(e.reason.length).toBeGreaterThan(0);
          for (const e of mine) expect(e.reason.length).toBeLessThanOrEqual(300);
          expect(rejectedInput.snapshot().simTcp - before.counted).toBe(expected.bad);
          expect(sender.bad).toEqual([]); // every frame the server wrote is well formed
          expect(sender.closed).toBe(false);
          expect(commands).not.toHaveBeenCalled();
          expect(runner.world.snapshot()).toEqual(initialWorld);
          expect(bystander.of("error")).toEqual([]);
        }),
        fuzzParams(150),
      );

      // A valid command after all that garbage is still read and carried out.
      await sender.send(encodeCommand({ type: "moveForward", arg: 500, id: 77 }));
      await eventually(() => commands.mock.calls.length === 1, "the valid command", 15_000);
      clock.advance(1000);
      const done = await sender.waitFor("move-done", (f) => f.arg.id === 77);
      expect(done.arg).toEqual({ id: 77, move: "moveForward" });
      expect(runner.world.pose()).toMatchObject({ x: 0.5, y: 1.5 });
    },
    fuzzTimeout(150, 200),
  );

  it(
    "clients that send garbage and hang up mid-frame leave the server serving the others",
    async () => {
      const calls = commands.mock.calls.length;
      const world = runner.world.snapshot();
      await fc.assert(
        fc.asyncProperty(badWrites, fc.boolean(), async (chunks, waitForGreeting) => {
          const rude = await SimTestClient.connect(port);
          if (waitForGreeting) await rude.waitFor("webpage-ready");
          for (const chunk of chunks) rude.socket.write(chunk);
          rude.socket.destroy();
          await eventually(() => server.clientCount() === 2, "the rude client gone", 15_000);
        }),
        fuzzParams(50),
      );
      const marker = `fuzz-probe-${++probe}`;
      await sender.send(frame({ type: marker }));
      await eventually(() => errors(sender).some((e) => e.reason.includes(marker)), marker, 15_000);
      expect(sender.closed).toBe(false);
      expect(bystander.closed).toBe(false);
      expect(commands.mock.calls.length).toBe(calls);
      expect(runner.world.snapshot()).toEqual(world);
    },
    fuzzTimeout(50, 200),
  );
});

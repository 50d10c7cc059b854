import net from "node:net";
import type { Logger } from "../shared/logger.js";
import { rejectedInput, type RejectedInput } from "../shared/rejectedInput.js";
import { encodeFrame, FrameDecoder } from "../shared/protocol/FrameCodec.js";
import type { SimFrame } from "../shared/protocol/frames.js";
import { HELLO, isHelloFrame, parseHello, type Dialect } from "../shared/protocol/hello.js";
import { eventToFrame } from "./eventToFrame.js";
import { frame2018 } from "./frames2018.js";
import { parseCommand } from "./parseCommand.js";
import type { SimRunner } from "./SimRunner.js";
import type { SimEvent, WorldCommand } from "./simTypes.js";
import { SonarSampler2018 } from "./SonarSampler2018.js";

export interface SimTcpServerOptions {
  runner: SimRunner;
  host?: string;
  /** 0 picks a free port; `start()` answers the bound one */
  port: number;
  logger: Logger;
  /** a client that lets this much output pile up unread is dropped; default 1 MiB */
  maxBacklogBytes?: number;
  /** told of every frame read and written (the composition root counts the frames in flight with it) */
  onFrame?: (direction: "in" | "out") => void;
  /** where malformed and unknown frames are counted (`/api/health`); default this process's registry */
  rejectedInput?: RejectedInput;
}

/** Longest `reason` sent back for a refused input, so an echo of hostile input stays small. */
const MAX_REASON = 300;

interface Client {
  socket: net.Socket;
  peer: string;
  /** "2018" until the first frame says otherwise: a 2018 client may only ever listen */
  dialect: Dialect;
  /** the first frame has been read: the dialect is settled */
  settled: boolean;
}

/**
 * The virtual-robot TCP protocol (ARCHITECTURE.md §4) in front of a SimRunner, in two dialects on one port,
 * chosen by each client (shared/protocol/hello.ts). Every client has its own socket and decoder (never keyed
 * by IP, unlike 2018) and gets `webpage-ready` on connect. A client whose first frame is a hello is answered
 * with a hello, `webpage-ready` again and the sonars that see the robot, then hears every World event in the
 * modern form. Every other client hears what the 2018 server sent: collisions by name, sonars sampled every
 * 0.8 s in signed world units under their 2018 names, nothing else; and its commands follow the 2018 rules
 * (a move without `arg` runs until a collision, a turn may run while it moves). A client hears its own
 * errors only: bad input, a refused command, a command the World ignored. The connection stays open. The
 * runner is the caller's: `stop()` closes the sockets, not the simulation.
 */
export class SimTcpServer {
  private readonly server: net.Server;
  private readonly clients = new Set<Client>();
  private readonly log: Logger;
  private readonly sampler: SonarSampler2018;
  private unsubscribe: Array<() => void> = [];
  /** whose command the runner is carrying out: a World refusal (`ignored`) is answered to it alone */
  private commanding: Client | null = null;

  constructor(private readonly opts: SimTcpServerOptions) {
    this.log = opts.logger;
    this.server = net.createServer((socket) => this.accept(socket));
    this.sampler = new SonarSampler2018(opts.runner, (frame) => this.broadcast("2018", frame));
  }

  /** Listen; resolves with the bound port. */
  async start(): Promise<number> {
    const { host = "127.0.0.1", port, runner } = this.opts;
    await new Promise<void>((resolve, reject) => {
      this.server.once("error", reject);
      this.server.listen(port, host, () => {
        this.server.off("error", reject);
        resolve();
      });
    });
    this.server.on("error", (err) => this.log.error({ err }, "sim tcp server error"));
    this.unsubscribe = [
      runner.onEvent((e) => this.worldEvent(e)),
      // a moved robot may have entered a beam; a restarted or reloaded room may show it in one
      runner.onActiveTick(() => {
        if (this.has2018Clients()) this.sampler.pokeAll();
      }),
    ];
    const bound = (this.server.address() as net.AddressInfo).port;
    this.log.info({ host, port: bound }, "sim listening (virtual-robot protocol)");
    return bound;
  }

  /** Stop listening and close every client socket; resolves when nothing is left open. */
  async stop(): Promise<void> {
    for (const off of this.unsubscribe) off();
    this.unsubscribe = [];
    this.sampler.stop();
    for (const c of this.clients) c.socket.destroy();
    this.clients.clear();
    if (!this.server.listening) return;
    await new Promise<void>((resolve) => this.server.close(() => resolve()));
  }

  /**
   * Cut every client's connection at once, as a network failure would, and go on listening (fault tests:
   * the robot adapter must notice and reconnect). Answers how many were cut.
   */
  dropClients(): number {
    const n = this.clients.size;
    for (const c of this.clients) c.socket.destroy();
    this.clients.clear();
    this.sampler.stop();
    if (n > 0) this.log.warn({ clients: n }, "dropped every sim client");
    return n;
  }

  /** Number of connected clients. */
  clientCount(): number {
    return this.clients.size;
  }

  private accept(socket: net.Socket): void {
    const client: Client = {
      socket,
      peer: `${socket.remoteAddress ?? "?"}:${socket.remotePort ?? "?"}`,
      dialect: "2018",
      settled: false,
    };
    this.clients.add(client);
    socket.setEncoding("utf8"); // a multi-byte character split across chunks is joined by the decoder
    socket.setNoDelay(true);
    const decoder = new FrameDecoder();
    socket.on("data", (chunk: string) => {
      for (const frame of decoder.push(chunk)) this.read(client, frame);
    });
    socket.on("error", (err) =>
      this.log.debug({ peer: client.peer, err: err.message }, "sim client socket error"),
    );
    socket.on("close", () => {
      this.clients.delete(client);
      if (!this.has2018Clients()) this.sampler.stop();
      this.log.debug({ peer: client.peer, clients: this.clients.size }, "sim client left");
    });
    this.log.debug({ peer: client.peer, clients: this.clients.size }, "sim client connected");
    this.send(client, { type: "webpage-ready", arg: {} });
    this.sampler.pokeAll(); // a 2018 client hears what the sonars see within 0.8 s, as from the 2018 page
  }

  private read(client: Client, frame: ReturnType<FrameDecoder["push"]>[number]): void {
    this.opts.onFrame?.("in");
    const first = !client.settled;
    client.settled = true;
    if (!frame.ok) return this.refuse(client, frame.error);
    if (isHelloFrame(frame.value)) {
      if (!first)
        return this.refuse(
          client,
          `hello: must be the connection's first frame (this one speaks the ${client.dialect} protocol)`,
        );
      const hello = parseHello(frame.value);
      if (!hello.ok) return this.refuse(client, hello.error);
      return this.greetModern(client);
    }
    const cmd = parseCommand(frame.value, client.dialect);
    if (!cmd.ok) this.refuse(client, cmd.error, idIn(frame.value));
    else if (!this.opts.runner.isRunning()) this.reply(client, "the simulation is not running", cmd.value.id);
    else this.command(client, cmd.value);
  }

  /** The hello's answer, then what a modern client needs to start: `webpage-ready` and the sonars' state. */
  private greetModern(client: Client): void {
    client.dialect = "modern";
    if (!this.has2018Clients()) this.sampler.stop();
    this.send(client, HELLO);
    this.send(client, { type: "webpage-ready", arg: {} });
    const at = this.opts.runner.simTime();
    for (const s of this.opts.runner.world.sonarState()) {
      if (s.distance === null) continue;
      this.send(
        client,
        eventToFrame({ type: "sonar", at, name: s.name, distance: s.distance, axis: s.axis }),
      );
    }
  }

  /** A command the World cannot take (it throws on what the protocol already refuses) is answered, not fatal. */
  private command(client: Client, cmd: WorldCommand): void {
    this.commanding = client;
    try {
      this.opts.runner.command(cmd);
    } catch (err) {
      this.log.error({ err, cmd }, "sim command failed");
      this.reply(client, `command failed: ${(err as Error).message}`, cmd.id);
    } finally {
      this.commanding = null;
    }
  }

  private worldEvent(e: SimEvent): void {
    if (e.type === "ignored") {
      // the runner answers a command before `command` returns, so the refusal reaches the one who sent it
      if (this.commanding) this.send(this.commanding, eventToFrame(e));
      else this.log.debug({ event: e }, "a command from outside the sim's port was ignored");
      return;
    }
    this.broadcast("modern", eventToFrame(e));
    const old = frame2018(e);
    if (old) this.broadcast("2018", old);
    if (e.type === "sonar" && this.has2018Clients()) this.sampler.poke(e.name);
  }

  /** Bad input (not JSON, not a command, wrong args): counted, then answered like any refusal. */
  private refuse(client: Client, reason: string, id?: number): void {
    (this.opts.rejectedInput ?? rejectedInput).count("simTcp");
    this.reply(client, reason, id);
  }

  private reply(client: Client, reason: string, id?: number): void {
    this.log.debug({ peer: client.peer, reason }, "sim refused a client input");
    const idPart = id === undefined ? {} : { id };
    this.send(client, { type: "error", arg: { reason: reason.slice(0, MAX_REASON), ...idPart } });
  }

  private has2018Clients(): boolean {
    for (const c of this.clients) if (c.dialect === "2018") return true;
    return false;
  }

  private broadcast(dialect: Dialect, frame: SimFrame): void {
    const text = encodeFrame(frame);
    for (const c of this.clients) if (c.dialect === dialect) this.write(c, text);
  }

  private send(client: Client, frame: SimFrame): void {
    this.write(client, encodeFrame(frame));
  }

  private write(client: Client, text: string): void {
    const { socket } = client;
    if (socket.destroyed || !socket.writable) return;
    if (socket.writableLength > (this.opts.maxBacklogBytes ?? 1024 * 1024)) {
      this.log.warn({ peer: client.peer }, "sim client does not read; dropping it");
      socket.destroy();
      return;
    }
    this.opts.onFrame?.("out");
    socket.write(text);
  }
}

/** The id of a refused command, when it has a usable one, so the sender can tell which command failed. */
function idIn(value: unknown): number | undefined {
  const id = typeof value === "object" && value !== null ? (value as { id?: unknown }).id : undefined;
  return typeof id === "number" && Number.isSafeInteger(id) && id >= 0 ? id : undefined;
}
